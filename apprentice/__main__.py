"""``python -m apprentice``: the same command tree as the ``apprentice`` console command."""

import sys

from apprentice.cli import main

sys.exit(main())
