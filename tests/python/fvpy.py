"""Helpers of the Python package's tests: the build's programs, source-tree
cases, and a real flexvlm-server on its own DDS domain."""

import json
import os
import signal
import subprocess
import sys
import tempfile
import time

SOURCE = os.environ.get("FLEXVLM_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("FLEXVLM_BINARY_DIR", os.path.join(SOURCE, "build"))
CLI = os.environ.get("FLEXVLM_CLI", os.path.join(BINARY, "clients", "cli", "flexvlm"))
SERVER = os.environ.get("FLEXVLM_SERVER_EXE", os.path.join(BINARY, "server", "flexvlm-server"))
MONITOR = os.environ.get("FLEXVLM_MONITOR_EXE", os.path.join(BINARY, "clients", "monitor", "flexvlm-monitor"))


def example(name):
    """Path of a case of examples/."""
    return os.path.join(SOURCE, "examples", name)


def example_dict(name):
    with open(example(name)) as f:
        return json.load(f)


def goland_flutter(**flags):
    """The Goland wing with a short strip-theory sweep (4 modes)."""
    d = example_dict("goland.json")
    d["name"] = "goland_py"
    d["flutter"] = dict({"speeds": {"min": 110.0, "max": 150.0, "step": 10.0}, "modes": 4}, **flags)
    return d


def run_cli(*args, check=True):
    """The build's `flexvlm` with args; its standard output parsed as JSON
    (commands are given --json -)."""
    p = subprocess.run([CLI] + list(args), capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("flexvlm %s: exit %d\n%s" % (" ".join(args), p.returncode, p.stderr))
    return json.loads(p.stdout) if p.stdout.strip() else None


def write_case(d, folder):
    path = os.path.join(folder, d["name"] + ".json")
    with open(path, "w") as f:
        json.dump(d, f)
    return path


def without(doc, keys):
    """doc with the given keys dropped at every depth (timing fields)."""
    if isinstance(doc, dict):
        return {k: without(v, keys) for k, v in doc.items() if k not in keys}
    if isinstance(doc, list):
        return [without(v, keys) for v in doc]
    return doc


# Fields that are wall-clock times (differ between any two runs).
TIMING = ("timing", "t_aero", "t_struct", "seconds")


class Server:
    """A real flexvlm-server of the build on domain `domain` and a service
    partition of this process, so that other tests (and other build trees)
    never meet it. Sets FLEXVLM_DOMAIN_ID / FLEXVLM_SERVICE in os.environ for
    the clients of this process."""

    def __init__(self, domain, server_id=None):
        if not os.environ.get("CYCLONEDDS_URI"):
            raise RuntimeError("CYCLONEDDS_URI is not set: refusing to run DDS processes")
        os.environ["FLEXVLM_DOMAIN_ID"] = str(domain)
        os.environ["FLEXVLM_SERVICE"] = "flexvlm.test.py.%d" % os.getpid()
        os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
        self.server_id = server_id or "pytest-%d-%d" % (os.getpid(), domain)
        self.log = tempfile.NamedTemporaryFile(prefix="fvpy_server_", suffix=".log", delete=False)
        self.proc = subprocess.Popen([SERVER, "--id", self.server_id], stdout=self.log, stderr=subprocess.STDOUT)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        os.unlink(self.log.name)

    def kill(self):
        """SIGKILL: the server dies without a word (a crash)."""
        self.proc.kill()
        self.proc.wait()
