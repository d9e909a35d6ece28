"""Generate the hostile-input corpus of ``tests/test_hostile.py`` (run from the repo root).

    python3 tests/data/hostile/make_corpus.py

Deterministic: the files are committed, and running this again rewrites them byte for byte.
Each case is described in ``README.md`` beside this script. The cases that cannot be files in
a repository (a FIFO, a symlink to ``/dev/zero``) or are too big to commit (100,000 and
1,000,000 keyframes) are made by the test itself.
"""

from __future__ import annotations

import re
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent.parent
TEST_LEXICON = ROOT / "tests" / "data" / "lexicon"
ANNA = ROOT / "models" / "anna"

#: What a hostile sign file replaces: AHOJ.xml of a copy of the test lexicon (lemma "ahoj").
AHOJ = (TEST_LEXICON / "signs" / "AHOJ.xml").read_text(encoding="utf-8")


def sign(name: str, text: str) -> None:
    (HERE / "signs").mkdir(exist_ok=True)
    (HERE / "signs" / name).write_text(text, encoding="utf-8")


def keyframes(body: str) -> str:
    return f'<keyframes gloss="AHOJ">\n{body}</keyframes>\n'


def signs() -> None:
    sign("time-1e15.xml", AHOJ.replace('time="200"', 'time="1e15"'))
    sign("time-1e308.xml", AHOJ.replace('time="200"', 'time="1e308"'))
    sign("hold-1e15.xml", AHOJ.replace('time="200"', 'time="200" hold="1e15"'))
    sign("sign-70-seconds.xml", AHOJ.replace('time="200"', 'time="40000" hold="30000"'))
    sign("keyframes-1001.xml", keyframes(
        '  <keyframe time="10"><angles boneName="PPredlokti" flex="90"/></keyframe>\n' * 1001))
    sign("keyframe-elements-200.xml", keyframes(
        '  <keyframe time="10">\n'
        + '    <quat boneName="PPaze" w="1" x="0" y="0" z="0"/>\n' * 200
        + '  </keyframe>\n'))
    sign("quat-w-1e308.xml", AHOJ.replace('w="0.94"', 'w="1e308"'))
    sign("angles-flex-1e308.xml", AHOJ.replace('flex="90"', 'flex="1e308"'))
    sign("place-offset-1e308.xml", keyframes(
        '  <keyframe time="200">\n'
        '    <place hand="P" location="chin" offset="0 -1e308 0"/>\n'
        '  </keyframe>\n'))
    sign("place-palm-1e308.xml", keyframes(
        '  <keyframe time="200">\n'
        '    <place hand="P" location="chin" palm="1e308 -1e308 0"/>\n'
        '  </keyframe>\n'))
    sign("time-arabic-indic-digits.xml", AHOJ.replace('time="200"', 'time="\u0663\u0660\u0660"'))
    sign("quat-fullwidth-digit.xml", AHOJ.replace('w="0.94"', 'w="\uff10.94"'))
    sign("time-underscore.xml", AHOJ.replace('time="200"', 'time="2_00"'))


def index(name: str, extra: str) -> None:
    (HERE / "index").mkdir(exist_ok=True)
    base = (TEST_LEXICON / "index.txt").read_text(encoding="utf-8")
    (HERE / "index" / name).write_bytes((base + extra).encode("utf-8"))


def indexes() -> None:
    lines = ["compound BN0 = AHOJ AHOJ"]
    lines += [f"compound BN{i} = BN{i - 1} BN{i - 1}" for i in range(1, 21)]
    index("compound-doubling.txt", "\n".join(lines) + ": bomba\n")
    lines = ["compound C0 = AHOJ"] + [f"compound C{i} = C{i - 1}" for i in range(1, 2000)]
    index("compound-chain-2000.txt", "\n".join(lines) + ": hloubka\n")
    index("nul-in-gloss.txt", "sign BOM\0BA: bomba\n")


def cal3d_file(name: str, data: bytes | str) -> None:
    (HERE / "cal3d").mkdir(exist_ok=True)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    (HERE / "cal3d" / name).write_bytes(raw)


def xml_vertex(i: int, extra: str = "", influences: str | None = None) -> str:
    inf = influences if influences is not None else '<INFLUENCE ID="1">1.0</INFLUENCE>'
    n = inf.count("<INFLUENCE")
    return (f'    <VERTEX ID="{i}" NUMINFLUENCES="{n}"><POS>0 0 {i * 0.001:.3f}</POS>'
            f'<NORM>0 -1 0</NORM>{extra}{inf}</VERTEX>\n')


def xml_mesh(submesh_attrs: str, vertices: str, tail: str = "") -> str:
    return ('<HEADER MAGIC="XMF" VERSION="1100"/>\n<MESH NUMSUBMESH="1">\n'
            f'  <SUBMESH {submesh_attrs} MATERIAL="0">\n{vertices}{tail}  </SUBMESH>\n</MESH>\n')


def cmf(submeshes: list[bytes]) -> bytes:
    return b"CMF\0" + struct.pack("<ii", 1100, len(submeshes)) + b"".join(submeshes)


def cmf_vertex(n_texcoords: int, influences: list[tuple[int, float]]) -> bytes:
    out = struct.pack("<6f", 0, 0, 1, 0, -1, 0) + struct.pack("<ii", -1, 0)
    out += struct.pack(f"<{2 * n_texcoords}f", *([0.5] * 2 * n_texcoords))
    out += struct.pack("<i", len(influences))
    out += b"".join(struct.pack("<if", b, w) for b, w in influences)
    return out


def cal3d_cases() -> None:
    skeleton = (ANNA / "anna.xsf").read_text(encoding="utf-8")
    # Bone 0 (the pelvis, the only root) becomes a child of bone 1, its own child: no root.
    cal3d_file("no-root.xsf", skeleton.replace("<PARENTID>-1</PARENTID>", "<PARENTID>1</PARENTID>", 1))
    cal3d_file("no-root.csf", _binary_skeleton_without_root(skeleton))
    # 300 vertices that each declare 100,000 texture coordinate sets (and have one):
    # 300 x 100,000 x 2 doubles = 480 MB allocated before the first vertex was read.
    verts = "".join(xml_vertex(i, "<TEXCOORD>0.5 0.5</TEXCOORD>") for i in range(300))
    cal3d_file("texcoords-100000.xmf", xml_mesh(
        'NUMVERTICES="300" NUMFACES="0" NUMLODSTEPS="0" NUMSPRINGS="0" NUMTEXCOORDS="100000"',
        verts))
    # 36 bytes: one submesh of no vertices and 200,000,000 texture coordinate sets.
    cal3d_file("texcoords-200000000.cmf", cmf([struct.pack("<6i", 0, 0, 0, 0, 0, 200_000_000)]))
    # 2,000 vertices, the first with 20,000 influences: a dense 2,000 x 20,000 influence table.
    vertices = [cmf_vertex(0, [(1, 1.0 / 20_000)] * 20_000)]
    vertices += [cmf_vertex(0, [(1, 1.0)]) for _ in range(1999)]
    cal3d_file("influences-20000.cmf", cmf([struct.pack("<6i", 0, 2000, 0, 0, 0, 0)
                                            + b"".join(vertices)]))
    # One vertex that declares 100,000,000 influences and has one.
    verts = xml_vertex(0).replace('NUMINFLUENCES="1"', 'NUMINFLUENCES="100000000"')
    cal3d_file("influences-declared-100000000.xmf", xml_mesh(
        'NUMVERTICES="1" NUMFACES="0" NUMLODSTEPS="0" NUMSPRINGS="0" NUMTEXCOORDS="0"', verts))
    # 1,000,000,000 springs declared (an 8 GB spring table), none present.
    verts = "".join(xml_vertex(i, "", '<INFLUENCE ID="1">1.0</INFLUENCE><PHYSIQUE>1</PHYSIQUE>')
                    for i in range(3))
    cal3d_file("springs-1000000000.xmf", xml_mesh(
        'NUMVERTICES="3" NUMFACES="0" NUMLODSTEPS="0" NUMSPRINGS="1000000000" NUMTEXCOORDS="0"',
        verts))
    # Numbers in other scripts' digits, which Python's float() reads and C's strtod does not.
    cal3d_file("pos-arabic-indic-digits.xmf", xml_mesh(
        'NUMVERTICES="1" NUMFACES="0" NUMLODSTEPS="0" NUMSPRINGS="0" NUMTEXCOORDS="0"',
        xml_vertex(0).replace("<POS>0 0 0.000</POS>", "<POS>0 0 \u0661.\u0665</POS>")))
    # Empty submeshes: valid Cal3D (an exporter writes one for an unused material).
    cal3d_file("empty-submesh.cmf", cmf([struct.pack("<6i", 0, 0, 0, 0, 0, 1)]))
    cal3d_file("empty-submesh.xmf", xml_mesh(
        'NUMVERTICES="0" NUMFACES="0" NUMLODSTEPS="0" NUMSPRINGS="0" NUMTEXCOORDS="1"', ""))
    # A cfg whose mesh name holds a NUL byte, and one whose scale is in Arabic-Indic digits.
    cal3d_file("nul-in-name.cfg", "skeleton=anna.xsf\nmesh=anna\0.xmf\n")
    cal3d_file("scale-arabic-indic-digits.cfg", "scale=\u0662\nskeleton=anna.xsf\nmesh=anna.xmf\n")


def _binary_skeleton_without_root(xsf: str) -> bytes:
    """The bundled skeleton in the binary layout (reference/cal3d.md §2), with bone 0's
    parent set to 1, written by hand: signtrans's own reader refuses to read it."""
    out = [b"CSF\0", struct.pack("<ii", 1100, xsf.count("<BONE "))]
    for i, bone in enumerate(re.findall(r"<BONE .*?</BONE>", xsf, re.S)):
        name = re.search(r'NAME="([^"]*)"', bone).group(1).encode("utf-8") + b"\0"
        values = []
        for tag in ("TRANSLATION", "ROTATION", "LOCALTRANSLATION", "LOCALROTATION"):
            values += [float(v) for v in re.search(fr"<{tag}>(.*?)</{tag}>", bone).group(1).split()]
        parent = int(re.search(r"<PARENTID>(.*?)</PARENTID>", bone).group(1))
        kids = [int(c) for c in re.findall(r"<CHILDID>(.*?)</CHILDID>", bone)]
        out.append(struct.pack("<i", len(name)) + name + struct.pack("<14f", *values))
        out.append(struct.pack(f"<ii{len(kids)}i", 1 if i == 0 else parent, len(kids), *kids))
    return b"".join(out)


if __name__ == "__main__":
    signs()
    indexes()
    cal3d_cases()
