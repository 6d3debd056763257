"""A run's results: its log as NumPy arrays, its metrics, statistics and events."""

import json
from collections import namedtuple

Event = namedtuple("Event", ["time", "block", "what"])
Event.__doc__ = "A state event of a run: its time, the block and what crossed (e.g. 'falling')."


def _optional_pandas():
    try:
        import pandas
    except ImportError as e:
        raise ImportError("to_pandas() needs pandas (Debian: python3-pandas)") from e
    return pandas


class Result:
    """What a run gives.

    Attributes:
        time: the output times, a NumPy array (the rows of signals.csv).
        columns: the logged columns' names, as in signals.csv's header ("time" first;
            a vector signal ``x`` of width n has columns ``x[0]`` ... ``x[n-1]``).
        data: every column, one NumPy array of rows x columns (time first), read-only.
        signals: log name -> NumPy array: one column for a scalar signal, rows x n for a
            vector signal of width n.
        metrics: the diagram's metrics (metrics.json), computed when the run completed.
        stats: the run's statistics (steps, right-hand sides, linear solver, ...).
        report: everything run.json records (status, solver settings, variants, parameters).
        status: "completed", "stopped" (a block ended the run), "failed" or "interrupted".
        message: why the run failed or stopped ("" when it completed).
        end_time: the time the run reached.
        events: the run's state events, as Event(time, block, what).
        out: the directory the run also wrote to (run(out=...)), or None.
    """

    def __init__(self, raw, report=None, out=None):
        self.data = raw["data"]
        self.columns = ["time"] + list(raw["columns"])
        self.time = self.data[:, 0]
        self._column_index = {name: i for i, name in enumerate(self.columns)}
        self.signals = {}
        first = 1
        for name, _reference, width in raw.get("log", []):
            if width == 1:
                self.signals[name] = self.data[:, first]
            else:
                self.signals[name] = self.data[:, first:first + width]
            first += width
        self.status = raw["status"]
        self.message = raw["message"]
        self.end_time = raw["end_time"]
        self.report = report if report is not None else json.loads(raw["report"])
        self.stats = self.report.get("statistics", {})
        self.metrics = json.loads(raw["metrics"])
        self.events = [Event(*e) for e in raw["events"]]
        self.out = out

    @property
    def completed(self):
        """True when the run reached its end (completed, or stopped by a block)."""
        return self.status in ("completed", "stopped")

    def __getitem__(self, name):
        """A logged signal by its log name (``result["x"]``), or one column by its name in
        signals.csv (``result["x[0]"]``, ``result["time"]``)."""
        if name in self.signals:
            return self.signals[name]
        if name in self._column_index:
            return self.data[:, self._column_index[name]]
        raise KeyError(f"no logged signal or column '{name}' (signals: "
                       f"{', '.join(self.signals) or 'none'})")

    def __contains__(self, name):
        return name in self.signals or name in self._column_index

    def keys(self):
        """The log names of the signals."""
        return self.signals.keys()

    def to_pandas(self):
        """The log as a pandas DataFrame indexed by time, one column per column of
        signals.csv. Needs pandas."""
        pandas = _optional_pandas()
        return pandas.DataFrame(self.data[:, 1:], columns=self.columns[1:],
                                index=pandas.Index(self.time, name="time"))

    def __repr__(self):
        return (f"<flotilla.Result {self.status} at t = {self.end_time}: {len(self.time)} rows, "
                f"{len(self.columns) - 1} columns, {self.stats.get('steps', 0)} steps>")
