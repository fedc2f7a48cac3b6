"""`python3 -m cac train | evaluate | presets`: the suite's learners on Gymnasium environments
(docs/gymnasium.md; the code is cac.gym)."""

import sys

from cac.gym.cli import main

if __name__ == "__main__":
    sys.exit(main())
