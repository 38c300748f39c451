"""``python -m apprentice``: the same command tree as the ``apprentice`` console command."""

import sys

try:
    from apprentice.cli import main
except KeyboardInterrupt:  # Ctrl-C while Python is still importing: as quiet as later
    sys.exit(130)

sys.exit(main())
