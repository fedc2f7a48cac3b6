"""Progress on stderr as the C++ CLI shows it (apps/cli_util.h): on a terminal one line rewritten
in place; elsewhere (a batch job's log, nohup, a pipe) one record line every interval, e.g.
``python3 -m cac train: 41000/100000 steps, 2150 steps/s, ETA 27s``. Quiet prints nothing."""

import sys
import time

LIVE_INTERVAL_S = 0.25  # the terminal line's refresh: looks live, costs nothing
DEFAULT_INTERVAL_S = 30.0  # the C++ CLI's default --progress-interval
MAX_INTERVAL_S = 86400.0


def duration_text(seconds):
    """'45s', '8m32s', '2h05m', as the C++ CLI's."""
    t = int(round(max(0.0, seconds)))
    if t >= 3600:
        return f"{t // 3600}h{(t % 3600) // 60:02d}m"
    if t >= 60:
        return f"{t // 60}m{t % 60:02d}s"
    return f"{t}s"


def rate_text(per_s):
    if per_s >= 100:
        return f"{per_s:.0f}"
    if per_s >= 1:
        return f"{per_s:.1f}"
    return f"{per_s:.2g}"


class Progress:
    def __init__(self, command, unit, quiet=False, interval=DEFAULT_INTERVAL_S, stream=None):
        self.command, self.unit, self.interval = command, unit, interval
        self.stream = stream or sys.stderr
        isatty = getattr(self.stream, "isatty", lambda: False)()
        self.live = not quiet and isatty
        self.records = not quiet and not isatty
        self.start = time.monotonic()
        self.next_record = self.start + interval
        self.last_live = None

    def record(self, done, total):
        elapsed = time.monotonic() - self.start
        out = f"{self.command}: {done}/{total} {self.unit}"
        if done > 0 and elapsed > 0:
            rate = done / elapsed
            return out + f", {rate_text(rate)} {self.unit}/s, ETA {duration_text((total - done) / rate)}"
        return out + f", {duration_text(elapsed)} in, none finished yet"

    def update(self, done, total, line=None):
        now = time.monotonic()
        if self.live:
            if self.last_live is not None and now - self.last_live < LIVE_INTERVAL_S:
                return
            self.last_live = now
            self.stream.write("\r\033[K" + (line() if line else self.record(done, total)))
            self.stream.flush()
        elif self.records and now >= self.next_record:
            self.next_record += self.interval
            if self.next_record <= now:
                self.next_record = now + self.interval
            self.stream.write(self.record(done, total) + "\n")
            self.stream.flush()

    def finish(self):
        if self.live and self.last_live is not None:
            self.stream.write("\n")
            self.stream.flush()
