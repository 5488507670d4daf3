"""What the scripts that run an archive in another master (ecos_run.py,
libcosim_run.py) print, and how the tests run them: in a subprocess, since
a native engine may end its process on some errors."""

import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

# Parameters read back after a run: (component, variable).
PARAMETERS = [("ship", "hs"), ("ship", "tp"), ("ship", "froude_scale"), ("deck", "mount_position_body[1]"),
              ("deck", "slow_motion_period"), ("controller", "communication_step")]
# The columns of every row after the time: the plant's, then the deck's
# (those the deck component has: BaseMotion in the deck archive has no load).
PLANT = ["p[1]", "p[2]", "p[3]", "rpy[1]", "rpy[2]", "rpy[3]"]
DECK = ["base_p[1]", "base_p[2]", "base_p[3]", "load_force_body[3]", "load_moment_body[2]"]
STEP = 1e-3


def run_script(script, *args, timeout=900):
    """The JSON the script `script` (in fmu-test/) printed last, run with
    `args`; its exit status must be 0."""
    done = subprocess.run([sys.executable, str(HERE / script), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])
