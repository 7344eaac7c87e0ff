"""setup.py — pip install of the impcontact package against an installed libimpcontact (its
flags from `pkg-config --cflags --libs impcontact`: install libimpcontact-dev, or the
library with `make install`, first; PKG_CONFIG_PATH for a prefix of your own).

    pip install ./python          # from the top of the source tree (a venv, or --user)

The autotools build (configure --enable-python) builds and installs the same package."""
import re
import shlex
import subprocess

from setuptools import Extension, setup


def pkg_config(*args):
    try:
        out = subprocess.run(["pkg-config", *args, "impcontact"], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        raise SystemExit("impcontact: pkg-config does not find libimpcontact (%s): install it first "
                         "(Debian: libimpcontact-dev; from source: make install), or set PKG_CONFIG_PATH" % e)
    return shlex.split(out)


def version():
    # the library's version is the package's (impcontact.h, the one place that sets it)
    return pkg_config("--modversion")[0]


flags = pkg_config("--cflags") + pkg_config("--libs")
ext = Extension(
    "impcontact._impcontact",
    sources=["impcontact/_impcontact.c"],
    include_dirs=[f[2:] for f in flags if f.startswith("-I")],
    library_dirs=[f[2:] for f in flags if f.startswith("-L")],
    runtime_library_dirs=[f[2:] for f in flags if f.startswith("-L") and not re.match(r"-L/usr/lib", f)],
    libraries=[f[2:] for f in flags if f.startswith("-l")],
    extra_compile_args=["-std=c11"],
)

setup(
    name="impcontact",
    version=version(),
    description="Plane contact of a punch on an elastic half-space with micro-undulations (libimpcontact)",
    packages=["impcontact"],
    package_data={"impcontact": ["__init__.pyi", "py.typed"]},
    ext_modules=[ext],
    install_requires=["numpy"],
    python_requires=">=3.9",
)
