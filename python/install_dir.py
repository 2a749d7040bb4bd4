"""Prints where `cmake --install` puts the standoff package, relative to the install prefix
argv[1] (relative, so that `cmake --install --prefix P` puts it under P)."""
import os
import sys
import sysconfig

prefix = sys.argv[1]
if "deb_system" in sysconfig.get_scheme_names():
    # Debian's interpreter reads <prefix>/lib/python3.X/dist-packages (site-packages is not on
    # its path); /usr itself is the distribution's own.
    if prefix.rstrip("/") == "/usr":
        print("lib/python3/dist-packages")
    else:
        print(f"lib/python{sysconfig.get_python_version()}/dist-packages")
else:
    platlib = sysconfig.get_path("platlib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
    print(os.path.relpath(platlib, prefix))
