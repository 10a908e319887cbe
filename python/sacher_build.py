"""A PEP 517 build backend for the sacher package: builds the project with its CMake, then packs
<build>/python/sacher (with the `sacher` program, which run/report/eval call) into a wheel.

The build folder is $SACHER_BUILD_DIR, else <repository>/build (scripts/setup.sh's)."""
import base64
import hashlib
import os
import stat
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

NAME, VERSION = "sacher", "0.1.0"
ROOT = Path(__file__).resolve().parent.parent


def _build_dir():
    return Path(os.environ.get("SACHER_BUILD_DIR", ROOT / "build"))


def _build():
    build = _build_dir()
    subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                    "-DCMAKE_BUILD_TYPE=Release", f"-DPYTHON_EXECUTABLE={sys.executable}"],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build), "--target", "sacher_python"], check=True)
    return build / "python" / NAME


def _tag():
    impl = f"cp{sys.version_info.major}{sys.version_info.minor}"
    plat = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{impl}-{impl}-{plat}"


def _metadata():
    return (f"Metadata-Version: 2.1\nName: {NAME}\nVersion: {VERSION}\n"
            "Summary: Goal-conditioned off-policy RL envs with Gymnasium's API\n"
            "Requires-Python: >=3.9\nRequires-Dist: numpy\n"
            "Provides-Extra: gymnasium\nRequires-Dist: gymnasium>=0.29; extra == \"gymnasium\"\n")


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    package = _build()
    files = {}
    for path in sorted(package.iterdir()):
        if path.suffix in (".py", ".so") and path.name != "_build.py":
            files[f"{NAME}/{path.name}"] = path.read_bytes()
    build_py = package / "_build.py"
    exe = build_py.read_text().split('SACHER_EXE = "', 1)[1].split('"', 1)[0]
    files[f"{NAME}/bin/sacher"] = Path(exe).read_bytes()
    # The installed package calls the program it carries; the report's figure scripts stay
    # those of the source tree the wheel was built from.
    files[f"{NAME}/_build.py"] = (
        '"""Where this installed sacher lives (written by python/sacher_build.py)."""\n'
        "import os\n"
        'SACHER_EXE = os.path.join(os.path.dirname(__file__), "bin", "sacher")\n'
        f'SOURCE_DIR = "{ROOT}"\n').encode()
    dist = f"{NAME}-{VERSION}.dist-info"
    files[f"{dist}/METADATA"] = _metadata().encode()
    files[f"{dist}/WHEEL"] = (f"Wheel-Version: 1.0\nGenerator: sacher_build\n"
                              f"Root-Is-Purelib: false\nTag: {_tag()}\n").encode()
    record = [_record_line(n, d) for n, d in files.items()] + [f"{dist}/RECORD,,"]
    files[f"{dist}/RECORD"] = ("\n".join(record) + "\n").encode()
    wheel = f"{NAME}-{VERSION}-{_tag()}.whl"
    with zipfile.ZipFile(Path(wheel_directory) / wheel, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
            # A regular file's mode (pip keeps the executable bit only with S_IFREG set).
            mode = 0o755 if name.endswith("bin/sacher") else 0o644
            info.external_attr = (stat.S_IFREG | mode) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    return wheel


def build_sdist(sdist_directory, config_settings=None):
    raise RuntimeError("sacher builds from its repository (pip install ./python); there is no "
                       "source distribution")


def get_requires_for_build_wheel(config_settings=None):
    return []
