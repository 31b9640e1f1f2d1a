"""The package as installed: `cmake --install` of the SDK into a temporary
prefix, then a fresh interpreter whose only path to flexvlm is
PREFIX/lib/python3/dist-packages (no source tree, no build tree, no
FLEXVLM_LIBRARY_PATH) imports it, finds the installed libraries through the
libdir written at install time and solves a case."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from fvpy import BINARY, example

SCRIPT = r"""
import json, os, sys
import flexvlm
prefix = sys.argv[1]
assert flexvlm.__file__.startswith(prefix), flexvlm.__file__
assert flexvlm.library_path().startswith(prefix), flexvlm.library_path()
for p in sys.path:
    assert "sdk/python" not in p and "build" not in os.path.basename(p), p
r = flexvlm.solve(sys.argv[2])
print(json.dumps({"version": flexvlm.__version__, "lib": flexvlm.library_version(), "CL": r.CL,
                  "doc": r.to_dict()}))
"""


class Installed(unittest.TestCase):
    def test_import_from_prefix(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", os.path.join(BINARY, "sdk"), "--prefix", prefix], check=True,
                           capture_output=True)
            site = os.path.join(prefix, "lib", "python3", "dist-packages")
            self.assertTrue(os.path.exists(os.path.join(site, "flexvlm", "_config.py")))
            env = {k: v for k, v in os.environ.items()
                   if k not in ("PYTHONPATH", "FLEXVLM_LIBRARY_PATH", "LD_LIBRARY_PATH")}
            env["PYTHONPATH"] = site
            p = subprocess.run([sys.executable, "-s", "-c", SCRIPT, prefix, example("ae249_flexible.json")],
                               cwd=prefix, env=env, capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            import json
            out = json.loads(p.stdout)
            self.assertEqual(out["version"], out["lib"])
            import flexvlm  # the build tree's, for the reference
            self.assertEqual(out["version"], flexvlm.__version__)
            self.assertEqual(out["doc"], flexvlm.solve(example("ae249_flexible.json")).to_dict())

    def test_version_mismatch_refused(self):
        # a copy of the package claiming another version than the library's
        import flexvlm
        with tempfile.TemporaryDirectory() as d:
            pkg = os.path.join(d, "flexvlm")
            shutil.copytree(os.path.dirname(flexvlm.__file__), pkg)
            with open(os.path.join(pkg, "_config.py"), "a") as f:
                f.write('VERSION = "99.0.0"\n')
            env = dict(os.environ, PYTHONPATH=d)
            p = subprocess.run([sys.executable, "-c", "import flexvlm"], env=env, cwd=d, capture_output=True,
                               text=True)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("99.0.0", p.stderr)
        self.assertIn(flexvlm.library_version(), p.stderr)
        self.assertIn("versions differ", p.stderr)

    def test_library_path_override_must_exist(self):
        env = dict(os.environ, FLEXVLM_LIBRARY_PATH="/nonexistent")
        p = subprocess.run([sys.executable, "-c", "import flexvlm"], env=env, capture_output=True, text=True)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("FLEXVLM_LIBRARY_PATH=/nonexistent", p.stderr)


if __name__ == "__main__":
    unittest.main()
