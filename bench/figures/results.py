"""The results file: what one measuring run found, as JSON, for the render step.

    {
      "format": "phongd-figures/1",
      "commit": "<git rev-parse HEAD>", "commit_short": "…", "tree": "clean" | "dirty: N paths …",
      "machine": {"cpu_model", "cores", "load_average_before", "load_average_after", "kernel",
                  "phongd_info": <phongd's /v1/info when measuring began: GL renderer, backend, workers>},
      "date": "<UTC, ISO 8601, when the run began>", "elapsed_s": …,
      "options": {"quick", "seconds", "alternations", "requests", "repetitions", …},
      "steps": {"<step>": {"elapsed_s", "commands": [...]}},
      "runs": {"<run>": {"step", "command", "units", …the run's values…}}
    }

A run is one measurement: a benchmark's entries, one wrk report, a table a
script printed. Each names its command (null where it was collected from raw
outputs that did not keep it) and the unit of each value ("units"; a Google
Benchmark entry carries its own time_unit). The render step reads nothing else."""
import json, os, platform

FORMAT = "phongd-figures/1"


class MissingRun(KeyError):
    """A block needs a run the results file does not hold (its step did not run)."""

    def __init__(self, run):
        super().__init__(run)
        self.run = run

    def __str__(self):
        return f"no run {self.run!r} in the results"


class Results:
    def __init__(self, data):
        if data.get("format") != FORMAT:
            raise ValueError(f"not a {FORMAT} results file (format {data.get('format')!r})")
        self.data = data

    @classmethod
    def new(cls, commit, commit_short, tree, options, date):
        return cls({"format": FORMAT, "commit": commit, "commit_short": commit_short, "tree": tree,
                    "machine": machine_facts(), "date": date, "elapsed_s": None, "options": dict(options),
                    "steps": {}, "runs": {}})

    @classmethod
    def load(cls, path):
        with open(path) as f:
            return cls(json.load(f))

    def save(self, path):
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w") as f:
            json.dump(self.data, f, indent=1, sort_keys=True)
            f.write("\n")

    # ------------------------------------------------------------ reading
    def __getitem__(self, key):
        return self.data[key]

    @property
    def options(self):
        return self.data["options"]

    @property
    def machine(self):
        return self.data["machine"]

    def has(self, run):
        return run in self.data["runs"]

    def run(self, name):
        """One run's record; MissingRun where its step did not run."""
        try:
            return self.data["runs"][name]
        except KeyError:
            raise MissingRun(name) from None

    def has_step(self, step):
        return step in self.data["steps"]

    # ------------------------------------------------------------ writing
    def add_run(self, step, name, command, units=None, **values):
        self.data["runs"][name] = {"step": step, "command": command, "units": units or {}, **values}

    def add_step(self, step, elapsed_s, commands):
        self.data["steps"][step] = {"elapsed_s": round(elapsed_s, 1), "commands": commands}


def machine_facts():
    cpu_model = "?"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu_model = line.split(":", 1)[1].strip()
                break
    return {"cpu_model": cpu_model, "cores": os.cpu_count(), "load_average_before": list(os.getloadavg()),
            "load_average_after": None, "kernel": platform.release()}
