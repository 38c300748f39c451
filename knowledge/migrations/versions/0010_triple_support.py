"""Each triple keeps its support: how many independent sources taught or confirmed it.

The planner ranks by support and reads every active triple at start-up; counting it from the
provenance there was a third of start-up at 100,000 triples. The store keeps `triple.support`
with every provenance row it writes, counted by the rule of `TripleRecord.support` (distinct
`Credit.source`s, the channel else the person; with a solution only who taught or confirmed
the solution). This revision counts it once for existing knowledge, by the same rule.

Revision ID: 0010
Revises: 0009
Create Date: 2026-12-16 19:45:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0010"
down_revision = "0009"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("triple") as batch:
        batch.add_column(sa.Column("support", sa.Integer(), nullable=False, server_default="0"))
    triple = sa.table("triple", sa.column("id"), sa.column("solution_id"), sa.column("support"))
    provenance = sa.table("provenance", sa.column("triple_id"), sa.column("part"),
                          sa.column("person_id"), sa.column("channel"))
    person = sa.table("person", sa.column("id"), sa.column("name"))
    source = sa.func.coalesce(provenance.c.channel, sa.literal("person ") + person.c.name)
    counted = (sa.select(sa.func.count(sa.distinct(source)))
               .select_from(provenance.join(person, person.c.id == provenance.c.person_id))
               .where(provenance.c.triple_id == triple.c.id,
                      sa.or_(triple.c.solution_id.is_(None),
                             provenance.c.part.in_(("solution", "confirmation"))))
               .scalar_subquery())
    op.execute(triple.update().values(support=counted))


def downgrade() -> None:
    with op.batch_alter_table("triple") as batch:
        batch.drop_column("support")
