"""Triples are indexed by when they were retracted: the knowledge's version (the retracted count)
and the retracted ids, read on every catch-up, no longer scan every triple.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-16 15:40:00
"""

from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_index("ix_triple_retracted_at", "triple", ["retracted_at"])


def downgrade() -> None:
    op.drop_index("ix_triple_retracted_at", table_name="triple")
