"""A workaround for pythonfmu 0.7.0's binary at the exit of a Python process that loaded it.

The binary keeps its interpreter guard in a global `std::shared_ptr` and resets it again from an
`__attribute__((destructor))` function. Its STB_GNU_UNIQUE symbols (libstdc++'s) make glibc keep it loaded
after dlclose, so it is still there at exit, where glibc runs the C++ static destructors (the shared_ptr's)
before the library's destructor functions: the second reset frees the same block twice. The heap is then
corrupt and the process may abort after every test has passed ("corrupted double-linked list", exit 134, in
about one run in ten here; valgrind shows the invalid access in `finalizePythonInterpreter` every time).

`release_pythonfmu_at_exit()` registers a Python exit handler that calls the binary's exported
`finalizePythonInterpreter()` first, while the shared_ptr is still alive, in every loaded copy (fmpy and
libcosim each unpack their own). In a Python host that only destroys an empty guard object (the host owns the
interpreter), and the later resets then find it empty. Call it in any Python process that loads such an FMU.
"""

from __future__ import annotations

import atexit
import ctypes
import os

_registered = False


def loaded_pythonfmu_binaries() -> list[str]:
    """Paths of the loaded shared libraries that export pythonfmu's finalizePythonInterpreter."""
    paths = []
    with open("/proc/self/maps", encoding="utf-8", errors="replace") as maps:
        for line in maps:
            fields = line.split(maxsplit=5)
            # A library whose file was removed since (the FMU's unpacked folder) shows as "PATH (deleted)";
            # the dynamic loader still knows it by PATH.
            path = fields[5].rstrip().removesuffix(" (deleted)") if len(fields) == 6 else ""
            if path.endswith(".so") and "/binaries/" in path:
                paths.append(path)
    found = []
    for path in dict.fromkeys(paths):
        try:
            library = ctypes.CDLL(path, mode=os.RTLD_NOLOAD)  # only if already loaded: never load one here
        except OSError:
            continue
        if hasattr(library, "finalizePythonInterpreter"):
            found.append(path)
    return found


def release_pythonfmu_binaries() -> None:
    for path in loaded_pythonfmu_binaries():
        finalize = ctypes.CDLL(path, mode=os.RTLD_NOLOAD).finalizePythonInterpreter
        finalize.restype, finalize.argtypes = None, []
        finalize()


def release_pythonfmu_at_exit() -> None:
    """Register release_pythonfmu_binaries to run at this process's exit (once)."""
    global _registered
    if not _registered:
        atexit.register(release_pythonfmu_binaries)
        _registered = True
