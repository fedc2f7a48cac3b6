"""`python3 -m cac`: train, evaluate and presets on Gymnasium environments (docs/gymnasium.md).
Exit 0 done, 1 runtime failure, 2 bad usage or input, each error one stderr line naming the
flag, file or key (the C++ CLI's contract); interrupted: 130."""

import argparse
import sys
import warnings

from cac.gym.files import RuntimeFailure, UsageError

PROG = "python3 -m cac"
MAX_SEED = 2**64 - 1
GYMNASIUM_HINT = ("gymnasium is not importable: `pip install gymnasium` where the Python package "
                  "index is reachable (docs/gymnasium.md)")


class Parser(argparse.ArgumentParser):
    """argparse whose errors are one line and exit 2 through main's handler."""

    def error(self, message):
        # "argument --seed: --seed: 'x' is not ...": the type's message names the flag already
        head, sep, rest = message.partition(": ")
        if sep and head.startswith("argument ") and rest.startswith(head[len("argument "):]):
            message = rest
        raise UsageError(message)


def integer(flag, low, high):
    def parse(text):
        try:
            v = int(text, 10)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{flag}: '{text[:40]}' is not an integer in [{low}, {high}]") from None
        if not low <= v <= high:
            raise argparse.ArgumentTypeError(
                f"{flag}: '{text[:40]}' is not an integer in [{low}, {high}]")
        return v

    return parse


def seconds(flag):
    def parse(text):
        from cac.gym.progress import MAX_INTERVAL_S

        try:
            v = float(text)
        except ValueError:
            v = float("nan")
        if not 0 < v <= MAX_INTERVAL_S:
            raise argparse.ArgumentTypeError(
                f"{flag}: '{text[:40]}' is not a number of seconds in (0, {MAX_INTERVAL_S:g}]")
        return v

    return parse


def parser():
    from cac.gym.preset import MAX_STEPS
    from cac.gym.progress import DEFAULT_INTERVAL_S

    p = Parser(prog=PROG, description="The suite's local-rule learners on Gymnasium "
               "environments, from per-environment presets (docs/gymnasium.md).")
    sub = p.add_subparsers(dest="command", parser_class=Parser)
    t = sub.add_parser("train", help="train on gymnasium.make(ENV_ID) with its preset")
    t.add_argument("--env", help="a registered Gymnasium id (no 'module:' form)")
    t.add_argument("--seed", type=integer("--seed", 0, MAX_SEED), help="default 1")
    t.add_argument("--steps", type=integer("--steps", 1, MAX_STEPS),
                   help="learn until the end of the episode in which the total reaches this")
    t.add_argument("--out", required=True, help="the run's folder")
    t.add_argument("--algo", help="a learner preset (cac presets) or a preset file NAME.json; "
                   "default: the environment preset's")
    t.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a learner key (agent.*) or a key of the environment preset")
    t.add_argument("--config", help="a run's config.json: rerun it (with --seed or --steps "
                   "changed, if given)")
    t.add_argument("--overwrite", action="store_true", help="replace an earlier run's results")
    t.add_argument("--quiet", action="store_true", help="no progress or summary output")
    t.add_argument("--progress-interval", type=seconds("--progress-interval"),
                   default=DEFAULT_INTERVAL_S, help="seconds between progress records off a "
                   "terminal (default 30)")
    e = sub.add_parser("evaluate", help="the saved learner, exploration off, over N episodes")
    e.add_argument("dir", metavar="DIR", help="a folder of python3 -m cac train")
    e.add_argument("--episodes", type=integer("--episodes", 1, 10**6), default=100,
                   help="default 100")
    e.add_argument("--seed", type=integer("--seed", 0, MAX_SEED), default=1,
                   help="seeds the first episode's reset (default 1)")
    e.add_argument("--overwrite", action="store_true", help="replace DIR/evaluation.json")
    s = sub.add_parser("presets", help="list the per-environment presets, or print one")
    s.add_argument("env", metavar="ENV_ID", nargs="?", help="print this id's preset as JSON "
                   "(the generic one built from its spaces if none is shipped)")
    return p


def import_gymnasium():
    try:
        import gymnasium
    except ImportError:
        raise UsageError(GYMNASIUM_HINT) from None
    import cac  # noqa: F401  (registers cac's own ids)

    return gymnasium


def check_env_id(gym, env_id, flag):
    """An id Gymnasium already knows. `module:Env` ids make Gymnasium import the module: an
    input never runs code, so they are refused before make() sees them."""
    if not isinstance(env_id, str) or not env_id:
        raise UsageError(f"{flag}: expected a Gymnasium id")
    shown = env_id if len(env_id) <= 80 else env_id[:77] + "..."
    shown = shown.encode("unicode_escape").decode()
    if ":" in env_id:
        raise UsageError(f"{flag}: '{shown}': ids of the form module:Env import a module; only "
                         "ids already registered are accepted")
    if env_id not in gym.registry:
        raise UsageError(f"{flag}: '{shown}' is not a registered Gymnasium id "
                         f"(`{PROG} presets` lists the shipped presets)")
    return env_id


def make_env(gym, env_id):
    try:
        return gym.make(env_id)
    except Exception as e:  # the environment's own constructor failed: a runtime failure
        raise RuntimeFailure(f"gymnasium.make('{env_id}'): {type(e).__name__}: {e}") from None


def one_line(text):
    return " ".join(str(text).split())


def show_warning(message, category, filename, lineno, file=None, line=None):
    """Python warnings (Gymnasium's checker) as one stderr line each."""
    sys.stderr.write(f"{PROG}: warning: {one_line(message)}\n")


def cmd_presets(args):
    from cac.gym import preset

    shipped = preset.shipped()
    if args.env is None:
        print(f"Gymnasium presets ({PROG} train --env ID; one file per id in "
              f"{preset.presets_dir()}). Learners marked * have a recorded tuning.\n")
        for env_id, (path, p) in shipped.items():
            lrn = p["learner"]
            names = [n + ("*" if e.get("provenance", {}).get("tuned") else "")
                     for n, e in lrn.get("presets", {}).items()]
            prov = p.get("provenance", {})
            print(f"  {env_id:<28}{p.get('summary', '')}")
            print(f"  {'':<28}dt {p['dt']:g} s, code {p['observation']['kind']}, action "
                  f"{p['action']['kind']}; learner {lrn['default']} (default); "
                  f"{', '.join(names)}")
            print(f"  {'':<28}tuning: {prov.get('docs') or prov.get('note', '')}")
        print(f"\nAny other registered id gets a generic preset built from its spaces (untuned); "
              f"`{PROG} presets ID` prints an id's preset.")
        return 0
    import json

    gym = import_gymnasium()
    env_id = check_env_id(gym, args.env, "ENV_ID")
    if env_id in shipped:
        print(json.dumps(shipped[env_id][1], indent=2))
        return 0
    env = make_env(gym, env_id)
    p = preset.generic(env, env_id)
    preset.build(p, env, f"generic preset of {env_id}")
    env.close()
    sys.stderr.write(f"{PROG}: note: no preset for {env_id} in {preset.presets_dir()}: a generic "
                     "one built from its spaces (untuned)\n")
    print(json.dumps(p, indent=2))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    warnings.showwarning = show_warning
    try:
        args = parser().parse_args(argv)
        if args.command is None:
            raise UsageError("a command is required (train | evaluate | presets)")
        if args.command == "presets":
            return cmd_presets(args)
        from cac.gym import commands

        return commands.train(args) if args.command == "train" else commands.evaluate(args)
    except KeyboardInterrupt:
        sys.stderr.write(f"{PROG}: interrupted: no results written\n")
        return 130
    except (UsageError, ValueError) as e:  # PresetError and the learner's own are ValueErrors
        sys.stderr.write(f"{PROG}: error: {one_line(e)}\n")
        return 2
    except (RuntimeFailure, RuntimeError, OSError) as e:
        sys.stderr.write(f"{PROG}: failure: {one_line(e)}\n")
        return 1
    except Exception as e:  # never a traceback: an unforeseen failure is still one line
        sys.stderr.write(f"{PROG}: failure: {type(e).__name__}: {one_line(e)}\n")
        return 1
