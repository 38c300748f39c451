"""Concepts keep the safety screen's verdict: why it flags one ("danger", "insult"), or empty.

A flagged concept is never said or suggested: the reasoner gets it as an `unsafe` fact. The
screen is on the language floor, above the knowledge base, so this revision cannot run it:
every concept learned before it is marked "unscreened", which counts as unsafe until the robot
screens it (at start-up, `nlp.safety.rescreen`) and writes the verdict. So knowledge a visitor
taught before the screen existed ("drink bleach") is never suggested again.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-17 10:00:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None

UNSCREENED = "unscreened"  # as knowledge.records.UNSCREENED at this revision


def upgrade() -> None:
    with op.batch_alter_table("concept") as batch:
        batch.add_column(sa.Column("unsafe", sa.String(length=40), nullable=False,
                                   server_default=""))
    concept = sa.table("concept", sa.column("unsafe", sa.String))
    op.get_bind().execute(concept.update().values(unsafe=UNSCREENED))


def downgrade() -> None:
    with op.batch_alter_table("concept") as batch:
        batch.drop_column("unsafe")
