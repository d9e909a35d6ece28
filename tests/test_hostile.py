"""Hostile input through the commands users run (issue 11, items 5 to 13).

Each case of ``tests/data/hostile/`` (see its README) and each case made here (FIFOs,
``/dev/zero``, files too big to commit) runs the real console script in a subprocess limited to
:data:`MEMORY_LIMIT` of address space, and must end in one clean ``Error:`` line: exit 1,
nothing on stdout, no traceback, no "internal error", no warning. The subprocess timeout is
generous (a shared CI runner); a hang shows as a timeout, and the time a refusal really takes
is measured by ``benchmarks/bench_hostile.py``. ``lexicon check`` lists problems on stdout
instead, and must list the case's.

The fast suite runs one command for one case of each numbered item; every other case and
command (a render, ``lexicon check``, ``preview``) is ``slow``, as are the exhaustive byte flips.
"""

from __future__ import annotations

import os
import resource
import shutil
import struct
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
HOSTILE = DATA / "hostile"
LEXICON = DATA / "lexicon"
CHAIN = DATA / "cal3d"
ANNA = ROOT / "models" / "anna"

#: The bar: 300 MB. Address space bounds resident memory from above, and a runaway
#: allocation fails at once instead of swapping the machine.
MEMORY_LIMIT = 300 * 1024 * 1024
#: Generous: the bar is 1 s, but a 2-core runner shared by several jobs starts Python slowly.
TIMEOUT = 30
TINY = ["--size", "16x16", "--fps", "5", "--samples", "0", "--no-shadows"]


def _limit_memory() -> None:  # runs in the child, before exec
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run(exe: list[str], *args: str, cwd: Path) -> subprocess.CompletedProcess:
    # One BLAS thread: OpenBLAS reserves address space per thread at import, which has
    # nothing to do with what signtrans allocates (and grows with the runner's cores).
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    env.pop("PYTHONWARNINGS", None)
    try:
        return subprocess.run([*exe, *args], cwd=cwd, env=env, capture_output=True, text=True,
                              timeout=TIMEOUT, preexec_fn=_limit_memory)
    except subprocess.TimeoutExpired:
        pytest.fail(f"signtrans {' '.join(args)} still running after {TIMEOUT} s (a hang)")


def clean(r: subprocess.CompletedProcess) -> None:
    for stream in (r.stdout, r.stderr):
        assert "Traceback" not in stream and "internal error" not in stream, r.stderr
        assert "Warning" not in stream and "warning" not in stream, r.stderr


def refused(r: subprocess.CompletedProcess, *fragments: str) -> str:
    """The run ended in exactly one ``Error:`` line holding every fragment; returns it."""
    clean(r)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert len(lines) == 1 and lines[0].startswith("Error: "), r.stderr
    assert r.stdout == "", r.stdout[:300]  # no plan, no half output
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


def listed(r: subprocess.CompletedProcess, *fragments: str) -> None:
    """``lexicon check`` found the problem: exit 1 and a line holding every fragment, either
    among the problems it lists on stdout or as the one ``Error:`` of a lexicon it cannot load."""
    clean(r)
    assert r.returncode == 1, (r.returncode, r.stdout, r.stderr)
    errs = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(errs) == 1, r.stderr
    lines = r.stdout.splitlines() + errs
    assert any(all(f in line for f in fragments) for line in lines), (fragments, lines[:20])


def succeeded(r: subprocess.CompletedProcess) -> None:
    clean(r)
    assert r.returncode == 0 and r.stderr == "", r.stderr


# -- building the cases ------------------------------------------------------------------------


def lexicon_with(tmp_path: Path, sign: Path | None = None, index: Path | None = None) -> Path:
    """A copy of the test lexicon whose ``signs/AHOJ.xml`` or ``index.txt`` is the case."""
    lex = tmp_path / "lex"
    shutil.copytree(LEXICON, lex)
    if sign is not None:
        shutil.copyfile(sign, lex / "signs" / "AHOJ.xml")
    if index is not None:
        shutil.copyfile(index, lex / "index.txt")
    return lex


def model_dir(tmp_path: Path) -> Path:
    """The bundled avatar's files (linked) and sites, in a folder of their own."""
    d = tmp_path / "model"
    d.mkdir()
    for f in ANNA.iterdir():
        (d / f.name).symlink_to(f)
    return d


def model_with(tmp_path: Path, skeleton: str = "anna.xsf", mesh: str = "anna.xmf") -> Path:
    """A cfg of the avatar with ``skeleton`` or ``mesh`` (names in :func:`model_dir`)."""
    d = tmp_path / "model" if (tmp_path / "model").exists() else model_dir(tmp_path)
    materials = "".join(f"material={m}\n" for m in sorted(p.name for p in ANNA.glob("*.xrf")))
    cfg = d / "case.cfg"
    cfg.write_text(f"skeleton={skeleton}\nmesh={mesh}\n{materials}", encoding="utf-8")
    return cfg


def with_part(tmp_path: Path, part: Path) -> Path:
    """A cfg of the avatar with one part replaced by the corpus file ``part``."""
    d = model_dir(tmp_path)
    shutil.copyfile(part, d / part.name)
    if part.suffix in (".xsf", ".csf"):
        return model_with(tmp_path, skeleton=part.name)
    if part.suffix == ".cfg":
        return d / part.name
    return model_with(tmp_path, mesh=part.name)


def json_cmd(lex: Path, word: str = "ahoj") -> list[str]:
    return ["--json", "--lexicon", str(lex), word]


# -- sign files ----------------------------------------------------------------------------------

slow = pytest.mark.slow

SIGN_CASES = [
    ("time-1e15.xml", "time='1e15' is more than 60000 ms"),                   # item 8
    ("time-1e308.xml", "time='1e308' is more than 60000 ms"),                 # item 8
    ("hold-1e15.xml", "hold='1e15' is more than 60000 ms"),
    ("sign-70-seconds.xml", "the sign lasts 70 s by this keyframe"),
    ("keyframes-1001.xml", "<keyframes> has more than 1000 child elements"),
    ("keyframe-elements-200.xml", "<keyframe> has 200 elements, more than one keyframe can"),
    ("quat-w-1e308.xml", "w='1e308' is out of range"),                       # item 11
    ("angles-flex-1e308.xml", "flex='1e308' is out of range (-360..360 degrees)"),
    ("place-offset-1e308.xml", "offset='-1e308' is out of range (-10..10 m)"),
    ("time-arabic-indic-digits.xml", "is not a number (digits must be ASCII 0-9)"),  # item 13
    ("quat-fullwidth-digit.xml", "w='\uff10.94' is not a number"),             # item 13
    ("time-underscore.xml", "time='2_00' is not a number"),
]
FAST_SIGN_CASES = ("time-1e15.xml", "time-1e308.xml", "quat-w-1e308.xml",
                   "time-arabic-indic-digits.xml")


@pytest.mark.parametrize(("name", "message"), [
    case if case[0] in FAST_SIGN_CASES else pytest.param(*case, marks=slow)
    for case in SIGN_CASES])
def test_hostile_sign_file_json(signtrans_exe, tmp_path, name, message):
    lex = lexicon_with(tmp_path, sign=HOSTILE / "signs" / name)
    refused(run(signtrans_exe, *json_cmd(lex), cwd=tmp_path), "AHOJ.xml:", "AHOJ: ", message)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "message"), SIGN_CASES)
def test_hostile_sign_file_everywhere(signtrans_exe, tmp_path, name, message):
    case = HOSTILE / "signs" / name
    lex = lexicon_with(tmp_path, sign=case)
    out = tmp_path / "out.gif"
    refused(run(signtrans_exe, "--lexicon", str(lex), "ahoj", "-o", str(out), *TINY,
                cwd=tmp_path), "AHOJ.xml:", message)
    assert not out.exists()
    listed(run(signtrans_exe, "lexicon", "check", str(lex), cwd=tmp_path), "AHOJ.xml:", message)
    refused(run(signtrans_exe, "preview", str(case), "-o", str(out), *TINY, cwd=tmp_path),
            name, message)
    assert not out.exists()


@slow
def test_a_palm_of_huge_components_is_a_direction_without_warnings(signtrans_exe, tmp_path):
    lex = lexicon_with(tmp_path, sign=HOSTILE / "signs" / "place-palm-1e308.xml")
    r = run(signtrans_exe, *json_cmd(lex), cwd=tmp_path)
    succeeded(r)
    assert '"gloss": "AHOJ"' in r.stdout


def test_json_validates_clips_as_a_render_does(signtrans_exe, tmp_path):  # item 12
    """A broken sign file was printed as a plan with exit 0 by --json, while a render failed."""
    lex = lexicon_with(tmp_path)
    (lex / "signs" / "AHOJ.xml").write_text(
        '<keyframes><keyframe time="0"><quat boneName="Ucho" w="1" x="0" y="0" z="0"/>'
        "</keyframe></keyframes>", encoding="utf-8")
    json_error = refused(run(signtrans_exe, *json_cmd(lex), cwd=tmp_path), "unknown bone 'Ucho'")
    out = tmp_path / "out.gif"
    render_error = refused(run(signtrans_exe, "--lexicon", str(lex), "ahoj", "-o", str(out),
                               *TINY, cwd=tmp_path))
    assert json_error == render_error


def big_sign(path: Path, n: int) -> Path:
    path.write_bytes(b'<keyframes gloss="AHOJ">' + b'<keyframe time="20"/>' * n + b"</keyframes>")
    return path


@pytest.mark.parametrize(("make", "message"), [
    # item 6: a FIFO hung every reader (open() waits for a writer)
    (lambda p: os.mkfifo(p), "is a FIFO (named pipe), not a regular file"),
    (lambda p: p.symlink_to("/dev/zero"), "is a character device, not a regular file"),
    # item 8: 100,000 keyframes (2 MB) planned 2,000 s and took 2.6 GB
    (lambda p: big_sign(p, 100_000), "<keyframes> has more than 1000 child elements"),
    # item 8: 1,000,000 keyframes (20 MB) were killed by the kernel at 23.5 GB
    (lambda p: big_sign(p, 1_000_000), "bytes, more than the limit of 4194304"),
], ids=["fifo", "dev-zero", "100000-keyframes", "1000000-keyframes"])
@pytest.mark.parametrize("command", ["json", pytest.param("check", marks=slow),
                                     pytest.param("preview", marks=slow)])
def test_made_sign_file(signtrans_exe, tmp_path, make, message, command):
    lex = lexicon_with(tmp_path)
    target = lex / "signs" / "AHOJ.xml"
    target.unlink()
    make(target)
    if command == "json":
        refused(run(signtrans_exe, *json_cmd(lex), cwd=tmp_path), "AHOJ.xml", message)
    elif command == "check":
        listed(run(signtrans_exe, "lexicon", "check", str(lex), cwd=tmp_path), "AHOJ.xml",
               message)
    else:
        refused(run(signtrans_exe, "preview", str(target), "-o", str(tmp_path / "p.gif"),
                    *TINY, cwd=tmp_path), message)


# -- index files ---------------------------------------------------------------------------------

INDEX_CASES = [
    # item 7: two million signs (out of memory); a 2,000-deep chain (RecursionError)
    ("compound-doubling.txt", "bomba", "BN20: compounds nest more than 16 deep",
     "BN6: compound expands to 128 signs, more than the limit of 64"),
    ("compound-chain-2000.txt", "hloubka", "C1999: compounds nest more than 16 deep",
     "C16: compounds nest more than 16 deep here"),
    # item 10: a NUL in a gloss reached os.stat ("embedded null byte")
    ("nul-in-gloss.txt", "bomba", "index.txt:17: a NUL byte: not a text file",
     "index.txt:17: a NUL byte"),
]


@pytest.mark.parametrize(("name", "word", "message", "check_message"), [
    case if case[0] != "nul-in-gloss.txt" else pytest.param(*case, marks=slow)
    for case in INDEX_CASES])
def test_hostile_index_gloss(signtrans_exe, tmp_path, name, word, message, check_message):
    lex = lexicon_with(tmp_path, index=HOSTILE / "index" / name)
    refused(run(signtrans_exe, "--gloss", "--lexicon", str(lex), word, cwd=tmp_path), message)
    listed(run(signtrans_exe, "lexicon", "check", str(lex), cwd=tmp_path), check_message)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "word", "message", "check_message"), INDEX_CASES)
def test_hostile_index_everywhere(signtrans_exe, tmp_path, name, word, message, check_message):
    lex = lexicon_with(tmp_path, index=HOSTILE / "index" / name)
    refused(run(signtrans_exe, *json_cmd(lex, word), cwd=tmp_path), message)
    out = tmp_path / "out.gif"
    refused(run(signtrans_exe, "--lexicon", str(lex), word, "-o", str(out), *TINY,
                cwd=tmp_path), message)
    assert not out.exists()


@pytest.mark.parametrize(("make", "message"), [
    (lambda p: os.mkfifo(p), "index.txt: is a FIFO (named pipe), not a regular file"),  # 6
    # item 10: read until a MemoryError at 5 GB
    (lambda p: p.symlink_to("/dev/zero"), "index.txt: is a character device, not a regular"),
], ids=["fifo", "dev-zero"])
@pytest.mark.parametrize("command", [["--gloss", "--lexicon", "LEX", "ahoj"],
                                     pytest.param(["lexicon", "check", "LEX"], marks=slow)],
                         ids=["gloss", "check"])
def test_made_index(signtrans_exe, tmp_path, make, message, command):
    lex = lexicon_with(tmp_path)
    (lex / "index.txt").unlink()
    make(lex / "index.txt")
    args = [str(lex) if a == "LEX" else a for a in command]
    refused(run(signtrans_exe, *args, cwd=tmp_path), message)


# -- model files ---------------------------------------------------------------------------------

MODEL_CASES = [
    ("no-root.xsf", "bone 0 ('Panev'): PARENTID links form a loop (0 → 1 → 0)"),   # item 5
    ("no-root.csf", "bone 0 ('Panev'): PARENTID links form a loop (0 → 1 → 0)"),   # item 5
    ("texcoords-100000.xmf", "NUMTEXCOORDS=100000 is more than the limit of 8"),   # item 9
    ("texcoords-200000000.cmf", "200000000 texture coordinate sets, more than"),   # item 9
    ("influences-20000.cmf", "20000 influences, more than the limit of 16"),       # item 9
    ("influences-declared-100000000.xmf", "NUMINFLUENCES=100000000 is more than"),
    ("springs-1000000000.xmf", "NUMSPRINGS=1000000000 but only 0 <SPRING> elements"),
    ("pos-arabic-indic-digits.xmf", "not a number"),                                # item 13
    ("nul-in-name.cfg", "nul-in-name.cfg:2: control character '\\x00'"),             # item 10
    ("scale-arabic-indic-digits.cfg", "scale must be a positive number, found '\u0662'"),
]


FAST_MODEL_CASES = ("no-root.xsf", "texcoords-100000.xmf", "texcoords-200000000.cmf",
                    "influences-20000.cmf", "nul-in-name.cfg")


@pytest.mark.parametrize(("name", "message"), [
    case if case[0] in FAST_MODEL_CASES else pytest.param(*case, marks=slow)
    for case in MODEL_CASES])
def test_hostile_model_file_json(signtrans_exe, tmp_path, name, message):
    cfg = with_part(tmp_path, HOSTILE / "cal3d" / name)
    refused(run(signtrans_exe, "--json", "--model", str(cfg), "ahoj", cwd=tmp_path),
            name, message)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "message"), MODEL_CASES)
def test_hostile_model_file_everywhere(signtrans_exe, tmp_path, name, message):
    cfg = with_part(tmp_path, HOSTILE / "cal3d" / name)
    out = tmp_path / "out.gif"
    refused(run(signtrans_exe, "--model", str(cfg), "ahoj", "-o", str(out), *TINY,
                cwd=tmp_path), name, message)
    refused(run(signtrans_exe, "preview", str(LEXICON / "signs" / "AHOJ.xml"), "--model",
                str(cfg), "-o", str(out), *TINY, cwd=tmp_path), name, message)
    assert not out.exists()


@pytest.mark.parametrize(("part", "message"), [
    ("anna.xmf", "anna.xmf: is a FIFO (named pipe), not a regular file"),
    ("sites.txt", "sites.txt: is a FIFO (named pipe), not a regular file"),
    ("case.cfg", "case.cfg: is a FIFO (named pipe), not a regular file"),
    ("anna.xsf", "anna.xsf: is a character device, not a regular file"),
], ids=["mesh-fifo", "sites-fifo", "cfg-fifo", "skeleton-dev-zero"])
@slow
def test_made_model_file(signtrans_exe, tmp_path, part, message):
    cfg = model_with(tmp_path)
    target = cfg.parent / part
    target.unlink()
    if part == "anna.xsf":
        target.symlink_to("/dev/zero")
    else:
        os.mkfifo(target)
    refused(run(signtrans_exe, "--json", "--model", str(cfg), "ahoj", cwd=tmp_path), message)


@pytest.mark.parametrize("name", ["empty-submesh.cmf",
                                  pytest.param("empty-submesh.xmf", marks=slow)])
def test_an_empty_submesh_loads(signtrans_exe, tmp_path, name):
    """Valid Cal3D: it loads (and renders as nothing, test_empty_submeshes_render_as_nothing)."""
    cfg = with_part(tmp_path, HOSTILE / "cal3d" / name)  # the only mesh: the skeleton plans
    r = run(signtrans_exe, "--json", "--model", str(cfg), "ahoj", cwd=tmp_path)
    succeeded(r)
    assert '"duration"' in r.stdout


# -- in process: the loaders themselves ----------------------------------------------------------


def test_a_parent_loop_is_refused_by_both_skeleton_readers():  # item 5
    from signtrans.character import cal3d
    from signtrans.errors import ModelError

    for name in ("no-root.xsf", "no-root.csf"):
        with pytest.raises(ModelError, match=r"PARENTID links form a loop \(0 → 1 → 0\)"):
            cal3d.read_skeleton(HOSTILE / "cal3d" / name)


def test_ik_refuses_a_hand_built_skeleton_with_a_parent_loop():  # item 5, past the readers
    from dataclasses import replace

    from signtrans.character import cal3d
    from signtrans.errors import ModelError
    from signtrans.motion.ik import solve_arm

    sk = cal3d.read_skeleton(ANNA / "anna.xsf")
    parents = sk.parents.copy()
    parents[0] = 1
    looped = replace(sk, parents=parents)
    with pytest.raises(ModelError, match="parents form a loop"):
        solve_arm(looped, np.tile([1.0, 0, 0, 0], (len(sk), 1)), "P", np.array([0, -0.3, 1.2]))


def test_compounds_expand_iteratively_within_bounds(tmp_path):  # item 7, the library API
    from signtrans.errors import LexiconError
    from signtrans.lexicon import Lexicon

    lex = Lexicon.load(lexicon_with(tmp_path, index=HOSTILE / "index" / "compound-chain-2000.txt"))
    assert lex.leaves("C15") == ("AHOJ",)  # 16 levels: the limit, and fine
    with pytest.raises(LexiconError, match="C16: compounds nest more than 16 deep"):
        lex.leaves("C16")
    lex = Lexicon.load(lexicon_with(tmp_path / "2", index=HOSTILE / "index" /
                                    "compound-doubling.txt"))
    assert len(lex.leaves("BN4")) == 32 and len(lex.leaves("BN5")) == 64
    with pytest.raises(LexiconError, match="BN6: compound expands to more than 64 signs"):
        lex.leaves("BN6")


def test_a_compound_join_keeps_the_bounds_of_a_sign(tmp_path):
    """Ten parts of 7 s each: every file is fine, the join lasts 70 s."""
    from signtrans.errors import LexiconError
    from signtrans.lexicon import Lexicon

    lex_dir = lexicon_with(tmp_path)
    (lex_dir / "signs" / "AHOJ.xml").write_text(
        '<keyframes><keyframe time="7000"/></keyframes>', encoding="utf-8")
    with open(lex_dir / "index.txt", "a", encoding="utf-8") as f:
        f.write("compound DLOUHO = " + " ".join(["AHOJ"] * 10) + ": dlouho\n")
    lex = Lexicon.load(lex_dir)
    with pytest.raises(LexiconError, match="DLOUHO: compound lasts 70 s, more than the limit"):
        lex.clip("DLOUHO")
    problems = [str(p) for p in lex.check()]
    assert len(problems) == 1 and "DLOUHO: compound lasts 70 s" in problems[0], problems


BINARY = ["chain.csf", "chain.cmf", "skin.crf", "wave.caf"]


def _reader(name: str):
    from signtrans.character import cal3d

    return {"csf": cal3d.read_skeleton, "cmf": cal3d.read_mesh, "crf": cal3d.read_material,
            "caf": cal3d.read_animation}[name[-3:]]


@pytest.mark.parametrize("every", [7, pytest.param(1, marks=slow)], ids=["sampled", "all"])
@pytest.mark.parametrize("name", BINARY)
def test_truncations_and_byte_flips_of_binary_files(tmp_path, name, every):
    """Truncations, and bytes of the file set to 0x00, 0xff and flipped in their top bit (every
    byte, or every 7th in the fast suite): a part or a ModelError naming the file, never
    another exception or a warning (a flipped float exponent gives values up to 3e38 or a
    signalling NaN, a flipped count up to 2**31)."""
    from signtrans.errors import ModelError

    data = (CHAIN / name).read_bytes()
    read = _reader(name)
    p = tmp_path / name
    variants = [data[:cut] for cut in range(0, len(data), every)]
    for i in range(0, len(data), every):
        for value in {0x00, 0xFF, data[i] ^ 0x80}:
            variants.append(data[:i] + bytes([value]) + data[i + 1:])
    refused_count = 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for v in variants:
            p.write_bytes(v)
            try:
                read(p)
            except ModelError as e:
                assert str(p) in str(e)
                refused_count += 1
    assert refused_count >= len(data) // every  # at least every truncation


@pytest.fixture(scope="module")
def binary_avatar(tmp_path_factory):
    """The avatar's skeleton in binary form (3.9 KB), beside links to its other files."""
    from signtrans.character import cal3d

    d = tmp_path_factory.mktemp("binary-avatar")
    for f in ANNA.iterdir():
        (d / f.name).symlink_to(f)
    cal3d.write_skeleton(cal3d.read_skeleton(ANNA / "anna.xsf"), d / "anna.csf")
    return d


def _flips(data: bytes, n: int, seed: int) -> list[tuple[int, int]]:
    rng = np.random.default_rng(seed)
    return [(int(i), int(b)) for i, b in zip(rng.integers(8, len(data), n),
                                              rng.integers(0, 256, n), strict=True)]


def test_byte_flips_of_the_avatar_skeleton_plan_without_warnings(binary_avatar, tmp_path):
    """A flipped skeleton that still loads goes through the motion stage (forward kinematics,
    the arm IK of a placed sign) with no warning: overflowing values are refused or harmless."""
    from signtrans.character import cal3d
    from signtrans.character.model import CoreModel
    from signtrans.character.sites import load_sites
    from signtrans.errors import SigntransError
    from signtrans.lexicon import Lexicon, Planner
    from signtrans.motion import Timeline

    lex = Lexicon.load(LEXICON)
    items = list(Planner(lex).plan("hlava ahoj"))
    resolved = [(i, lex.clips_for(i)) for i in items]
    data = (binary_avatar / "anna.csf").read_bytes()
    p = tmp_path / "anna.csf"
    loaded = 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for i, b in _flips(data, 40, seed=11):
            p.write_bytes(data[:i] + bytes([b]) + data[i + 1:])
            try:
                skeleton = cal3d.read_skeleton(p)
                model = CoreModel("x", skeleton, source=str(binary_avatar / "anna.cfg"))
                sites = load_sites(model)
                Timeline.build(resolved, skeleton, sites=sites)
            except SigntransError:
                continue
            loaded += 1
    assert loaded > 10  # most flips hit a float, and a float that loads must plan quietly


@pytest.mark.slow
def test_byte_flips_of_the_avatar_skeleton_through_the_cli(signtrans_exe, binary_avatar,
                                                          tmp_path):
    d = tmp_path / "m"
    d.mkdir()
    for f in binary_avatar.iterdir():
        if f.name != "anna.csf":
            (d / f.name).symlink_to(f.resolve())
    cfg = d / "case.cfg"
    cfg.write_text((ANNA / "anna.cfg").read_text().replace("anna.xsf", "anna.csf"))
    data = (binary_avatar / "anna.csf").read_bytes()
    for i, b in _flips(data, 12, seed=5):
        (d / "anna.csf").write_bytes(data[:i] + bytes([b]) + data[i + 1:])
        r = run(signtrans_exe, "--json", "--model", str(cfg), "hlava", cwd=tmp_path)
        if r.returncode == 0:
            succeeded(r)
        else:  # the skeleton refused, or a later stage (a renamed bone that a sign names)
            refused(r)


@pytest.mark.gl
def test_empty_submeshes_render_as_nothing():
    """Submeshes without vertices, or whose vertices have no influences at all (a (v, 0)
    influence table), used to stop the renderer with "cannot reshape"."""
    from dataclasses import replace

    from render_fixtures import make_character

    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.model import Mesh, Submesh
    from signtrans.errors import RenderError
    from signtrans.render import Renderer
    from signtrans.render.context import create_context

    try:
        create_context().release()
    except RenderError as e:
        pytest.skip(f"no OpenGL context: {e}")
    model = make_character()
    empty = Submesh(material=0, positions=np.zeros((0, 3)), normals=np.zeros((0, 3)),
                    texcoords=np.zeros((0, 1, 2)), influence_bones=np.zeros((0, 0), np.int32),
                    influence_weights=np.zeros((0, 0)), faces=np.zeros((0, 3), np.int32),
                    collapse_ids=np.zeros(0, np.int32), collapse_counts=np.zeros(0, np.int32))
    # one far-away point, no faces, no influences: drawn as nothing
    lone = replace(empty, positions=np.array([[0.0, 5.0, 0.0]]), normals=np.array([[0, -1.0, 0]]),
                   texcoords=np.zeros((1, 1, 2)), influence_bones=np.zeros((1, 0), np.int32),
                   influence_weights=np.zeros((1, 0)), collapse_ids=np.full(1, -1, np.int32),
                   collapse_counts=np.zeros(1, np.int32))
    padded = replace(model, meshes=model.meshes + (Mesh("empty", (empty, lone)),))
    rest = pose_transforms(model.skeleton, {})
    with Renderer(model, 32, 32, antialias="none", shadows=False) as r:
        want = r.render(rest)
        camera = r.camera
    with Renderer(padded, 32, 32, camera=camera, antialias="none", shadows=False) as r:
        got = r.render(rest)
    np.testing.assert_array_equal(got, want)


def test_numbers_in_files_are_ascii():  # item 13, each reader
    from signtrans.errors import KeyframeError
    from signtrans.lexicon.keyframes import parse_keyframes
    from signtrans.xmlsafe import parse_float, parse_int

    assert parse_float(" -1.5e3\n") == -1500.0 and parse_int("+12") == 12
    for text in ("\u0663\u0660\u0660", "1_000", "\uff15", "0x10", "", "1e", "\u0131nf"):
        with pytest.raises(ValueError):
            parse_float(text)
    for text in ("\u0663", "1_0", "1.0", "+"):
        with pytest.raises(ValueError):
            parse_int(text)
    with pytest.raises(KeyframeError, match="digits must be ASCII"):
        parse_keyframes(b'<keyframes><keyframe time="\xd9\xa3\xd9\xa0\xd9\xa0"/></keyframes>',
                        "x.xml")


def test_struct_of_the_36_byte_mesh():
    """The corpus file is what its README says: 36 bytes, 2e8 texture coordinate sets."""
    data = (HOSTILE / "cal3d" / "texcoords-200000000.cmf").read_bytes()
    assert len(data) == 36 and struct.unpack_from("<6i", data, 12)[5] == 200_000_000
