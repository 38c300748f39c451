"""Provenance keeps which robot learned it: a fleet shares one knowledge base.

A nullable column: knowledge learned before this revision, and imports, name no robot.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-16 15:00:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("provenance") as batch:
        batch.add_column(sa.Column("robot", sa.String(length=200), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("provenance") as batch:
        batch.drop_column("robot")
