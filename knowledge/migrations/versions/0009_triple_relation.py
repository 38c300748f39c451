"""What a triple's cause is to its problem: its consequence ("It is freezing" -> "I will get
cold") or its origin ("My back hurts" <- "I carried heavy bags"). Every triple learned before
was taught as a consequence.

Revision ID: 0009
Revises: 0008
Create Date: 2026-12-16 19:55:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0009"
down_revision = "0008"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("triple") as batch:
        batch.add_column(sa.Column("relation", sa.String(length=20), nullable=False,
                                   server_default="consequence"))


def downgrade() -> None:
    with op.batch_alter_table("triple") as batch:
        batch.drop_column("relation")
