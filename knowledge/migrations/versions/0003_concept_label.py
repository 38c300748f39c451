"""Concepts keep their label: the name lists and graphs show ("freezing", "my feet hurting").

The language floor makes a concept's label when it makes the concept, and the knowledge base
stores it. Rows made before this revision get the label they were shown with until now, made
here once. A migration is history, so the rule is written out as it stood at this revision
rather than imported from the application (which may change, and is a floor above).

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-16 14:00:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None


def _label_as_of_0003(phrase: str, kind: str, subject: str) -> str:
    from lemminflect import getInflection

    def ing(word: str) -> str:
        forms = getInflection(word, tag="VBG")
        return forms[0] if forms else word

    if subject:
        if kind == "state":
            return f"{subject} being {phrase}"
        first, _, rest = phrase.partition(" ")
        return " ".join(w for w in (subject, ing(first) if kind == "verb" else first, rest) if w)
    if kind == "verb" and " " not in phrase and not phrase.endswith("ing"):
        return ing(phrase)
    return phrase


def upgrade() -> None:
    with op.batch_alter_table("concept") as batch:
        batch.add_column(sa.Column("label", sa.String(length=500), nullable=False,
                                   server_default=""))
    connection = op.get_bind()
    concept = sa.table("concept", sa.column("id", sa.Integer), sa.column("phrase", sa.String),
                       sa.column("kind", sa.String), sa.column("subject", sa.String),
                       sa.column("label", sa.String))
    rows = connection.execute(sa.select(concept.c.id, concept.c.phrase, concept.c.kind,
                                        concept.c.subject)).all()
    updates = [{"row": row.id, "label": _label_as_of_0003(row.phrase, row.kind, row.subject)}
               for row in rows]
    if updates:
        connection.execute(concept.update().where(concept.c.id == sa.bindparam("row"))
                           .values(label=sa.bindparam("label")), updates)


def downgrade() -> None:
    with op.batch_alter_table("concept") as batch:
        batch.drop_column("label")
