"""The ctypes mirrors of the package against the C layout: a C program
compiled against the public headers (layout.c) prints sizeof, and every
field's offset and size, of each mirrored struct; any difference (a field
added, moved or retyped in a header and not in the package) fails."""

import ctypes
import json
import os
import subprocess
import unittest

from flexvlm import _lib


class Layout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        exe = os.environ["FLEXVLM_PY_LAYOUT"]
        cls.c = json.loads(subprocess.run([exe], check=True, capture_output=True, text=True).stdout)

    def test_every_struct_mirrored(self):
        self.assertEqual(sorted(self.c), sorted(_lib.STRUCTS))

    def test_sizes_and_offsets(self):
        for name, cls in _lib.STRUCTS.items():
            with self.subTest(struct=name):
                c = self.c[name]
                self.assertEqual(ctypes.sizeof(cls), c["size"], "sizeof(%s)" % name)
                fields = [f[0] for f in cls._fields_]
                self.assertEqual(fields, list(c["fields"]), "fields of %s" % name)
                for f in fields:
                    off, size = c["fields"][f]
                    self.assertEqual(getattr(cls, f).offset, off, "offsetof(%s, %s)" % (name, f))
                    self.assertEqual(getattr(cls, f).size, size, "sizeof(%s.%s)" % (name, f))

    def test_a_wrong_mirror_is_seen(self):
        # the check itself: a mirror with one field of the wrong type differs
        class bad(ctypes.Structure):
            _fields_ = [("code", ctypes.c_int), ("msg", ctypes.c_char * 256)]
        self.assertNotEqual(ctypes.sizeof(bad), self.c["fv_error"]["size"])


if __name__ == "__main__":
    unittest.main()
