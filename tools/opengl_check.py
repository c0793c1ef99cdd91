#!/usr/bin/env python3
"""Compares `tutor raster` with OpenGL on random hand-written clip-space triangles.

A development aid, not part of CI. It needs Mesa's llvmpipe, headless through EGL, and
PyOpenGL with numpy (Debian: libegl-mesa0 libgl1-mesa-dri python3-opengl python3-numpy):

    python3 tools/opengl_check.py target/release/tutor [SCENES] [SEED]

Each scene is a few triangles of every kind the clipper has to handle (ordinary, w <= 0,
w = 0 exactly, all behind the eye, crossing near or far, 1e30, far off to a side, degenerate).
The tutor rasterizes the scene file; OpenGL draws the same clip-space positions with a
pass-through vertex shader, depth test LESS, both windings. It prints how many pixels agree
on coverage and on the winning triangle, and the largest differences of window depth and of
the perspective-correct and noperspective attributes where both drew the same triangle.
"""
import json
import os
import random
import subprocess
import sys
import tempfile

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")
import ctypes  # noqa: E402

import numpy as np  # noqa: E402
from OpenGL import EGL  # noqa: E402
from OpenGL import GL  # noqa: E402

W, H = 64, 48


def context():
    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    assert EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor))
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    config = EGL.EGLConfig()
    n = EGL.EGLint()
    assert EGL.eglChooseConfig(display, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(config), 1, ctypes.pointer(n))
    surface = EGL.eglCreatePbufferSurface(display, config, (EGL.EGLint * 5)(EGL.EGL_WIDTH, W, EGL.EGL_HEIGHT, H, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    ctx_attrs = (EGL.EGLint * 5)(EGL.EGL_CONTEXT_MAJOR_VERSION, 3, EGL.EGL_CONTEXT_MINOR_VERSION, 3, EGL.EGL_NONE)
    ctx = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, ctx_attrs)
    assert EGL.eglMakeCurrent(display, surface, surface, ctx)
    return GL.glGetString(GL.GL_RENDERER).decode()


VS = """#version 330
layout(location = 0) in vec4 clip;
layout(location = 1) in vec4 attr;
layout(location = 2) in float tri;
out vec4 a_persp;
noperspective out vec4 a_noperspective;
flat out float id;
void main() { gl_Position = clip; a_persp = attr; a_noperspective = attr; id = tri; }
"""
FS = """#version 330
in vec4 a_persp;
noperspective in vec4 a_noperspective;
flat in float id;
layout(location = 0) out vec4 o_id;
layout(location = 1) out vec4 o_persp;
layout(location = 2) out vec4 o_noperspective;
void main() { o_id = vec4(id, gl_FragCoord.z, 0, 1); o_persp = a_persp; o_noperspective = a_noperspective; }
"""


def program():
    def shader(kind, src):
        s = GL.glCreateShader(kind)
        GL.glShaderSource(s, src)
        GL.glCompileShader(s)
        assert GL.glGetShaderiv(s, GL.GL_COMPILE_STATUS), GL.glGetShaderInfoLog(s)
        return s

    p = GL.glCreateProgram()
    GL.glAttachShader(p, shader(GL.GL_VERTEX_SHADER, VS))
    GL.glAttachShader(p, shader(GL.GL_FRAGMENT_SHADER, FS))
    GL.glLinkProgram(p)
    assert GL.glGetProgramiv(p, GL.GL_LINK_STATUS), GL.glGetProgramInfoLog(p)
    return p


def framebuffer():
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    for k in range(3):
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA32F, W, H, 0, GL.GL_RGBA, GL.GL_FLOAT, None)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0 + k, GL.GL_TEXTURE_2D, tex, 0)
    depth = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT32F, W, H)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    GL.glDrawBuffers(3, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1, GL.GL_COLOR_ATTACHMENT2])
    assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE


def gl_draw(tris):
    """id (−1 none), window depth, attr persp, attr noperspective; row 0 at the top."""
    verts = np.array([[*v["clip"], *v["attr"], t] for t, tri in enumerate(tris) for v in tri], dtype=np.float32)
    GL.glViewport(0, 0, W, H)
    GL.glClearBufferfv(GL.GL_COLOR, 0, np.array([-1, 1, 0, 0], np.float32))
    GL.glClearBufferfv(GL.GL_COLOR, 1, np.zeros(4, np.float32))
    GL.glClearBufferfv(GL.GL_COLOR, 2, np.zeros(4, np.float32))
    GL.glClearBufferfv(GL.GL_DEPTH, 0, np.array([1.0], np.float32))
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDisable(GL.GL_CULL_FACE)
    vbo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, verts.nbytes, verts, GL.GL_STATIC_DRAW)
    stride = 9 * 4
    for loc, (size, offset) in enumerate([(4, 0), (4, 16), (1, 32)]):
        GL.glEnableVertexAttribArray(loc)
        GL.glVertexAttribPointer(loc, size, GL.GL_FLOAT, False, stride, ctypes.c_void_p(offset))
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(verts))
    GL.glDeleteBuffers(1, [vbo])
    out = []
    for k in range(3):
        GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0 + k)
        data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_FLOAT)
        out.append(np.frombuffer(data, np.float32).reshape(H, W, 4)[::-1])
    ids = np.round(out[0][..., 0]).astype(np.int32)
    return ids, out[0][..., 1], out[1], out[2]


def screen_linear(tri, x, y):
    """The attributes interpolated linearly in screen space over the whole triangle at (x, y)."""
    s = [((v["clip"][0] / v["clip"][3] + 1) * W / 2, (v["clip"][1] / v["clip"][3] + 1) * H / 2) for v in tri]
    (x0, y0), (x1, y1), (x2, y2) = s
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if area == 0 or not np.isfinite(area):
        return None
    a = ((x1 - x) * (y2 - y) - (x2 - x) * (y1 - y)) / area
    b = ((x2 - x) * (y0 - y) - (x0 - x) * (y2 - y)) / area
    attrs = np.array([v["attr"] for v in tri])
    return a * attrs[0] + b * attrs[1] + (1 - a - b) * attrs[2]


def vertex(rng, kind):
    w = rng.uniform(0.2, 5.0)
    x, y, z = (rng.uniform(-1.3, 1.3) * w for _ in range(3))
    if kind == "behind" or (kind == "mixed" and rng.random() < 0.35):
        w = rng.uniform(-3.0, 0.0)
        z = rng.uniform(-3.0, 3.0)
    elif kind == "w0" and rng.random() < 0.4:
        w, z = 0.0, 0.0
    elif kind == "huge" and rng.random() < 0.4:
        big = rng.choice([1e6, 1e12, 1e30])
        if rng.random() < 0.3:
            # The whole vertex scaled by 1e30: the same point, in homogeneous coordinates.
            x, y, z, w = x * big, y * big, z * big, w * big
        else:
            x, y = rng.choice([(big, y), (x, -big), (big * rng.choice([-1, 1]), big)])
    elif kind == "far" and rng.random() < 0.5:
        z = w * rng.uniform(0.9, 3.0)
    elif kind == "side" and rng.random() < 0.5:
        x = w * rng.uniform(200.0, 5000.0) * rng.choice([-1, 1])
    return {"clip": [x, y, z, w], "attr": [rng.random(), rng.random(), rng.random(), 1.0]}


def triangle(rng):
    kind = rng.choice(["ordinary", "mixed", "mixed", "behind", "w0", "huge", "far", "side", "degenerate"])
    tri = [vertex(rng, "mixed" if kind == "degenerate" else kind) for _ in range(3)]
    if kind == "degenerate":
        tri[2] = dict(tri[rng.choice([0, 1])])
    return tri


def main():
    tutor = sys.argv[1]
    scenes = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 12)
    print("OpenGL:", context())
    GL.glUseProgram(program())
    vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vao)
    framebuffer()
    totals = dict(pixels=0, coverage_agree=0, covered_gl=0, covered_tutor=0, id_agree=0, both=0)
    worst = dict(depth=0.0, persp=0.0, noperspective=0.0)
    depth_over = 0
    mismatches = []
    failures = []
    nop_off = {"through w <= 0": 0, "other": 0}
    nop_exact = {"tutor": 0, "OpenGL": 0, "pixels": 0}
    with tempfile.TemporaryDirectory() as tmp:
        for s in range(scenes):
            tris = [triangle(rng) for _ in range(rng.randint(1, 5))]
            path = os.path.join(tmp, f"s{s}.json")
            with open(path, "w") as f:
                json.dump({"width": W, "height": H, "triangles": tris}, f)
            out = os.path.join(tmp, f"o{s}")
            run = subprocess.run([tutor, "raster", path, "--out", out], capture_output=True)
            if run.returncode != 0:
                failures.append((run.returncode, run.stderr.decode(errors="replace").strip().splitlines()[-1:]))
                continue
            t_id = np.load(os.path.join(out, "id.npy"))
            t_depth = np.load(os.path.join(out, "depth.npy"))
            t_persp = np.load(os.path.join(out, "attr_persp.npy"))
            t_nop = np.load(os.path.join(out, "attr_noperspective.npy"))
            g_id, g_depth, g_persp, g_nop = gl_draw(tris)
            totals["pixels"] += W * H
            totals["coverage_agree"] += int(((t_id >= 0) == (g_id >= 0)).sum())
            mismatches.append((int(((t_id >= 0) != (g_id >= 0)).sum()), int((g_id >= 0).sum()), int((t_id >= 0).sum()), tris))
            totals["covered_gl"] += int((g_id >= 0).sum())
            totals["covered_tutor"] += int((t_id >= 0).sum())
            totals["id_agree"] += int((t_id == g_id).sum())
            both = (t_id >= 0) & (t_id == g_id)
            totals["both"] += int(both.sum())
            if both.any():
                d = np.abs(t_depth - g_depth)[both]
                worst["depth"] = max(worst["depth"], float(d.max()))
                depth_over += int((d > 1e-5).sum())
                # Relative to the attribute's size: at 1e30, float32 rounding is 1e23.
                rel = lambda a, b: np.abs(a - b).max(-1)[both] / (1.0 + np.abs(b).max(-1)[both])
                worst["persp"] = max(worst["persp"], float(rel(t_persp, g_persp).max()))
                worst["noperspective"] = max(worst["noperspective"], float(rel(t_nop, g_nop).max()))
                # noperspective along an edge through w <= 0 has no screen-space meaning (the
                # far end projects through infinity): count those apart.
                crosses = np.array([any(v["clip"][3] <= 0 for v in tri) for tri in tris])
                off = rel(t_nop, g_nop) > 1e-3
                ids_off = t_id[both][off]
                nop_off["through w <= 0"] += int(crosses[ids_off].sum())
                nop_off["other"] += int((~crosses[ids_off]).sum())
                # Where every w > 0, noperspective has an exact value: the screen-space
                # barycentrics of the whole (unclipped) projected triangle.
                rows, cols = np.nonzero(both)
                for r, c, k in zip(rows, cols, t_id[both]):
                    if crosses[k]:
                        continue
                    exact = screen_linear(tris[k], c + 0.5, H - 1 - r + 0.5)
                    if exact is None:
                        continue
                    scale = 1.0 + np.abs(exact).max()
                    nop_exact["tutor"] += int(np.abs(t_nop[r, c] - exact).max() / scale > 1e-3)
                    nop_exact["OpenGL"] += int(np.abs(g_nop[r, c] - exact).max() / scale > 1e-3)
                    nop_exact["pixels"] += 1
                if os.environ.get("SHOW_NOP") and (~crosses[ids_off]).sum() > 0:
                    k = int(ids_off[~crosses[ids_off]][0])
                    print("noperspective differs:", json.dumps([v["clip"] for v in tris[k]]))
    if os.environ.get("SHOW_WORST"):
        for n, g, t, tris in sorted(mismatches, key=lambda m: -m[0])[: int(os.environ["SHOW_WORST"])]:
            print(f"{n} pixels differ (OpenGL {g}, tutor {t}):", json.dumps([[v["clip"] for v in tri] for tri in tris]))
    if failures:
        print(f"tutor raster failed on {len(failures)} scenes (left out below), e.g. exit {failures[0][0]}: {failures[0][1]}")
    p = totals["pixels"]
    print(f"{scenes} scenes of {W}x{H}, {p} pixels")
    print(f"covered: OpenGL {totals['covered_gl']}, tutor {totals['covered_tutor']}")
    print(f"coverage agrees on {totals['coverage_agree']} ({100 * totals['coverage_agree'] / p:.4f}%)")
    print(f"winning triangle agrees on {totals['id_agree']} ({100 * totals['id_agree'] / p:.4f}%)")
    print(f"where both drew the same triangle ({totals['both']} pixels): largest |depth difference| "
          f"{worst['depth']:.2e} ({depth_over} over 1e-5), largest relative attribute difference "
          f"{worst['persp']:.2e} perspective-correct, {worst['noperspective']:.2e} noperspective")
    print(f"noperspective off by more than 1e-3 (relative) on {nop_off['other']} pixels of triangles with every "
          f"w > 0 and {nop_off['through w <= 0']} of triangles with a vertex at w <= 0")
    print(f"against the exact screen-linear value ({nop_exact['pixels']} pixels of triangles with every w > 0): "
          f"tutor off by more than 1e-3 on {nop_exact['tutor']}, OpenGL on {nop_exact['OpenGL']}")


if __name__ == "__main__":
    main()
