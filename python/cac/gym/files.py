"""Outputs of `python3 -m cac` that never replace an input, a symlink or a device: an output
folder claimed under the suite's folder lock (DIR/.sweep.lock, the C++ CLI's), files written
whole (a temporary file, then a rename), and the learning curve drawn by gnuplot with its data
passed as data (no label or path of the run ever enters the script's text).
"""

import errno
import fcntl
import os
import re
import stat
import subprocess

from cac.gym.parts import PresetError

LOCK_FILE = ".sweep.lock"  # the C++ CLI's: a Python and a C++ run never share a folder
TEMP_MARKER = ".tmp."
PNG_TRAILER = b"\x00\x00\x00\x00IEND\xaeB`\x82"
# A label gnuplot may show: reaches the plot as a data column header, and even then only in this
# plain form (registered Gymnasium ids are of it).
PLAIN_LABEL = re.compile(r"^[A-Za-z0-9_./-]{1,80}$")


class UsageError(ValueError):
    """Bad usage or input: exit 2, one line."""


class RuntimeFailure(RuntimeError):
    """A failure while running (I/O, a diverged learner, a broken environment): exit 1."""


class OutDir:
    """An output folder for one run: created if missing, locked while the run lives, holding no
    earlier run's results unless `overwrite` (then those are removed first, so that the folder
    never mixes two runs). `inputs`: files the run reads, which it must never replace."""

    def __init__(self, path, flag, results, overwrite, inputs=()):
        if not path:
            raise UsageError(f"{flag}: empty folder name")
        self.path, self.flag = path, flag
        if os.path.lexists(path) and not os.path.isdir(path):
            raise UsageError(f"{flag} {path}: exists and is not a folder")
        try:
            os.makedirs(path, exist_ok=True)
        except OSError as e:
            raise RuntimeFailure(f"cannot create folder {path}: {e.strerror}") from None
        self._lock = self._take_lock()
        found = [name for name in results if os.path.lexists(os.path.join(path, name))]
        for name in found:
            self.check_target(name, inputs)
        if found and not overwrite:
            raise UsageError(f"{flag} {path}: holds an earlier run's results "
                             f"({', '.join(found)}); --overwrite replaces them")
        for name in found:
            os.remove(os.path.join(path, name))
        self._remove_stale_temps(results)

    def _take_lock(self):
        lock = os.path.join(self.path, LOCK_FILE)
        try:
            fd = os.open(lock, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC | os.O_NOFOLLOW, 0o644)
        except OSError as e:
            if e.errno == errno.ELOOP:
                raise UsageError(f"{self.flag} {self.path}: {LOCK_FILE} is a symlink") from None
            raise RuntimeFailure(f"cannot open lock file {lock}: {e.strerror}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            raise UsageError(f"{self.flag} {self.path}: another cac run is writing there") from None
        return fd

    def _remove_stale_temps(self, results):
        # Under the lock no other writer exists: a killed writer's temporaries are stale.
        for name in os.listdir(self.path):
            if any(name.startswith(r + TEMP_MARKER) for r in results):
                try:
                    os.remove(os.path.join(self.path, name))
                except OSError:
                    pass

    def check_target(self, name, inputs=()):
        """Refuses to replace `name` if it is a symlink, not a regular file, or one of `inputs`."""
        target = os.path.join(self.path, name)
        try:
            st = os.lstat(target)
        except FileNotFoundError:
            return
        if stat.S_ISLNK(st.st_mode):
            raise UsageError(f"{target}: is a symlink; not replaced")
        if not stat.S_ISREG(st.st_mode):
            raise UsageError(f"{target}: is not a regular file; not replaced")
        for f in inputs:
            try:
                if os.path.samefile(target, f):
                    raise UsageError(f"{target}: is an input of this run ({f}); not replaced")
            except OSError:
                pass

    def write(self, name, text, inputs=()):
        """Writes DIR/name whole, after check_target."""
        self.check_target(name, inputs)
        write_atomic(os.path.join(self.path, name), text)

    def close(self):
        if self._lock is not None:
            os.close(self._lock)
            self._lock = None


def write_atomic(path, text):
    """Writes `text` whole: a temporary file beside `path`, then a rename onto it. A symlink or a
    non-regular file at `path` is refused (UsageError); an I/O error is a RuntimeFailure and
    leaves neither a half file nor the temporary."""
    if os.path.lexists(path):
        st = os.lstat(path)
        if stat.S_ISLNK(st.st_mode) or not stat.S_ISREG(st.st_mode):
            raise UsageError(f"{path}: is a symlink or not a regular file; not replaced")
    tmp = f"{path}{TEMP_MARKER}{os.getpid()}"
    data = text.encode() if isinstance(text, str) else text
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC,
                     0o644)
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view):]
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise RuntimeFailure(f"cannot write {path}: {e.strerror}") from None


def read_text(path, flag, limit=256 << 20):
    """A regular file's text (an input), UsageError naming `flag` and the file otherwise."""
    try:
        st = os.stat(path)
        if not stat.S_ISREG(st.st_mode):
            raise UsageError(f"{flag} {path}: not a regular file")
        if st.st_size > limit:
            raise UsageError(f"{flag} {path}: larger than {limit >> 20} MiB")
        with open(path, encoding="utf-8") as f:
            return f.read()
    except UnicodeDecodeError:
        raise UsageError(f"{flag} {path}: not UTF-8 text") from None
    except OSError as e:
        raise UsageError(f"{flag} {path}: cannot read ({e.strerror})") from None


def plot_learning_curve(out, label, episodes, evaluations, threshold):
    """DIR/learning_curve.png: the training episodes' returns and the deterministic evaluations'
    means against the total steps. `episodes`: (total_steps, return); `evaluations`:
    (total_steps, mean_return). Returns None, or a one-line reason it was not drawn (no gnuplot,
    gnuplot failed): the CSV files are the result, the plot a view of them."""
    import shutil

    if not shutil.which("gnuplot"):
        return "gnuplot not found on PATH (apt-get install gnuplot-nox); no learning_curve.png"
    name = "learning_curve.png"
    out.check_target(name)
    tmp = f"{name}{TEMP_MARKER}{os.getpid()}"
    title = label if PLAIN_LABEL.match(label or "") else "environment"
    # The script is constant text: the numbers and the title arrive on stdin as data blocks.
    script = ["set terminal pngcairo size 900,540 font ',10'", f"set output '{tmp}'",
              "set xlabel 'total steps'", "set ylabel 'return'", "set key bottom right",
              "set grid"]
    plots = ["'-' using 1:2 with points pt 7 ps 0.3 lc rgb '#9ecae1' title columnheader",
             "'-' using 1:2 with linespoints pt 7 lc rgb '#d95f02' title columnheader"]
    data = [f'"{title}: training episodes"'] + [f"{s} {r:.17g}" for s, r in episodes] + ["e"]
    data += ['"deterministic evaluation (mean)"']
    data += [f"{s} {r:.17g}" for s, r in evaluations] + ["e"]
    if threshold is not None:
        plots.append("'-' using 1:2 with lines dt 2 lc rgb 'black' title columnheader")
        last = max([s for s, _ in episodes] + [1])
        data += ['"threshold"', f"0 {threshold:.17g}", f"{last} {threshold:.17g}", "e"]
    text = "\n".join(script + ["plot " + ", ".join(plots)] + data) + "\n"
    try:
        done = subprocess.run(["gnuplot"], input=text, text=True, cwd=out.path,
                              capture_output=True, timeout=120)
        path = os.path.join(out.path, tmp)
        ok = done.returncode == 0 and os.path.isfile(path)
        if ok:
            with open(path, "rb") as f:
                f.seek(max(0, os.path.getsize(path) - len(PNG_TRAILER)))
                ok = f.read() == PNG_TRAILER
        if not ok:
            if os.path.lexists(path):
                os.remove(path)
            return "gnuplot failed to draw learning_curve.png"
        out.check_target(name)
        os.replace(path, os.path.join(out.path, name))
    except (OSError, subprocess.TimeoutExpired) as e:
        return f"gnuplot failed to draw learning_curve.png ({e})"
    return None


__all__ = ["OutDir", "PresetError", "RuntimeFailure", "UsageError", "plot_learning_curve",
           "read_text", "write_atomic"]
