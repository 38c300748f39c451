"""Derive data/valence.yaml from VADER's lexicon, once, so the robot reads no package at run time.

    pip download --no-deps vaderSentiment && unzip vaderSentiment-*.whl   # MIT licence
    .venv/bin/python tools/derive_valence.py vaderSentiment/vader_lexicon.txt > data/valence.yaml

VADER (Hutto and Gilbert, 2014) rates 7,500 English words from -4 (most negative) to +4 by the
mean of ten human raters. The table keeps the single words rated clearly one way or the other
(|mean| >= THRESHOLD): nlp/situations.py reads a state said of someone or something with a
negative word as a problem ("I feel awful", "The traffic is horrendous") and a state that goes
with a positive word as none ("It's warm and sunny"). Licence: data/VADER-LICENSE.
"""

from __future__ import annotations

import sys
from pathlib import Path

THRESHOLD = 1.5
# Rated by VADER's raters as text, not as what a person says of themselves or a place.
NOT_VALENCE = {"no", "yes", "like", "please", "ok", "okay", "lol", "thanks", "thank", "help",
               "want", "free", "care", "hope", "sure", "true", "welcome", "miss", "kill",
               "killing", "dying", "die", "sick", "wicked", "dope", "bad"}


def main() -> None:
    path = Path(sys.argv[1] if len(sys.argv) > 1 else "vaderSentiment/vader_lexicon.txt")
    negative: list[str] = []
    positive: list[str] = []
    for line in path.read_text(encoding="utf-8").splitlines():
        word, mean, *_ = line.split("\t")
        if not word.isalpha() or not word.islower() or word in NOT_VALENCE:
            continue
        if float(mean) <= -THRESHOLD:
            negative.append(word)
        elif float(mean) >= THRESHOLD:
            positive.append(word)
    print("# Derived from VADER's vader_lexicon.txt (vaderSentiment 3.3.2) by")
    print("# tools/derive_valence.py; do not edit by hand. Licence (MIT): data/VADER-LICENSE.")
    print(f"negative: [{', '.join(sorted(negative))}]")
    print(f"positive: [{', '.join(sorted(positive))}]")


if __name__ == "__main__":
    main()
