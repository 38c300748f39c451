"""Concepts remember their subject ("my feet" hurt, "the music" is loud).

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-14 06:45:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    # A server default fills the rows of knowledge bases made before this migration.
    with op.batch_alter_table("concept") as batch:
        batch.add_column(sa.Column("subject", sa.String(length=500), nullable=False,
                                   server_default=""))


def downgrade() -> None:
    with op.batch_alter_table("concept") as batch:
        batch.drop_column("subject")
