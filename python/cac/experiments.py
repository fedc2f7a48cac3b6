"""cac.train (one trial of `cac train`) and cac.TwoCue (the two-cue experiment of `cac cues`)."""

import numpy as np

from cac import _cac

# The critics of the paper's figure (`critic="both"`); any registered one runs (_cac.critics()).
CRITICS = tuple(_cac.figure_critics())


def train(task=None, algo=None, dt=None, seed=1, max_epochs=None, tuned_for=None, **params):
    """One training trial, as ``cac train --task --algo --dt --seed --max-epochs --tuned-for
    --set``, resolved by the same code: the same epochs for the same arguments, and None means
    the flag's default (the task's learner, cac-rbf-boot-ct on paper2014; paper2014, or the task
    an old alias names; the task's dt; 40,000 epochs). params are full ``--set`` keys
    (``task.a_max``, ``agent.actor.noise_std``; as keywords ``task__a_max=5.0``). Returns a
    dict: success, epochs_to_success (None if stuck), epochs, steps, wall_s, log (epochs.csv's
    columns as arrays) and agent (the trained cac.Agent)."""
    return _cac.train(task, algo, dt, seed, max_epochs, tuned_for, **params)


class TwoCue:
    """The Figure 3 experiment: `nets` independently seeded critics trained on the two-cue
    stream and probed after `early` and `late` trials. params are ``cac cues --set`` keys
    (``task.gap_steps``, ``cascade.hidden_step``, ...)."""

    def __init__(self, critic="both", nets=100, early=100, late=400, seed=1, **params):
        if critic == "both":
            self.critics = list(CRITICS)
        elif critic in _cac.critics():
            self.critics = [critic]
        else:
            known = "|".join(_cac.critics())
            raise ValueError(f"--critic: unknown critic '{critic}' ({known}|both)")
        # Refused now, as `cac cues` refuses them before it starts, not in run().
        _cac.check_two_cue(self.critics[0], nets, early, late, seed, **params)
        self.nets, self.early, self.late, self.seed = nets, early, late, seed
        self.params = params

    def run(self):
        """td.csv's columns as numpy arrays: critic, phase, probe, step, td_mean, td_sem,
        value_mean (one row per critic, phase, probe and step)."""
        parts = []
        for c in self.critics:
            cols = _cac.two_cue(c, self.nets, self.early, self.late, self.seed, **self.params)
            cols["critic"] = [c] * len(cols["step"])
            parts.append(cols)
        out = {}
        for key in ("critic", "phase", "probe"):
            out[key] = np.array(sum((list(p[key]) for p in parts), []))
        for key in ("step", "td_mean", "td_sem", "value_mean"):
            out[key] = np.concatenate([p[key] for p in parts])
        return out

    @staticmethod
    def trace(result, critic, phase, probe, column="td_mean"):
        """One probe's column over its steps, e.g. trace(r, "cascade", "late", "cue2")."""
        rows = (
            (result["critic"] == critic) & (result["phase"] == phase) & (result["probe"] == probe)
        )
        return result[column][rows]
