"""Phrases learned to mean a known concept: "Do you mean like being cold?" - "Yes."

One row per phrase key: the concept it means, who said so, when, and which robot asked.

Revision ID: 0008
Revises: 0007
Create Date: 2026-12-16 17:30:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0008"
down_revision = "0007"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "concept_equivalence",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("phrase_key", sa.String(length=500), nullable=False, unique=True),
        sa.Column("phrase", sa.String(length=500), nullable=False),
        sa.Column("concept_id", sa.Integer(), sa.ForeignKey("concept.id"), nullable=False),
        sa.Column("person_id", sa.Integer(), sa.ForeignKey("person.id"), nullable=False),
        sa.Column("at", sa.DateTime(), nullable=False),
        sa.Column("robot", sa.String(length=200), nullable=True),
    )


def downgrade() -> None:
    op.drop_table("concept_equivalence")
