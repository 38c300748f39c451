"""The trust policy: where each provenance row came from, and who approved a triple.

`provenance.channel` names the source a row counts as (`apprentice chat`'s console session, an
import file); None means the person is the source (a suite's people, a body in the mall, rows
from before this revision). `triple.approved_at` / `approved_by` record an operator's review
(`kb approve`). All nullable: existing knowledge keeps its support and is unreviewed.

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-16 17:00:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("provenance") as batch:
        batch.add_column(sa.Column("channel", sa.String(length=200), nullable=True))
    with op.batch_alter_table("triple") as batch:
        batch.add_column(sa.Column("approved_at", sa.DateTime(), nullable=True))
        batch.add_column(sa.Column("approved_by", sa.String(length=200), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("triple") as batch:
        batch.drop_column("approved_by")
        batch.drop_column("approved_at")
    with op.batch_alter_table("provenance") as batch:
        batch.drop_column("channel")
