//! Lesson 4: the Blinn-Phong terms. The shading itself is `src/shading.rs` (tags 4.1–4.4); this
//! lesson renders the course's scene once into a G-buffer (the interpolated view-space position
//! and re-normalized normal of every pixel) and shows each term from it, the vectors at one
//! probe pixel, the exponent, the falloff and the common mistakes.
//!
//! - `scene.rs`: the course's lights and constants, the render, the side view, the probe.
//! - `figures.rs`: the terms, the probe's vectors, the exponents.
//! - `plots.rs`: the lobe (n·h)^p against the angle, the 1/r² falloff on a plane.
//! - `frequencies.rs`: flat, Gouraud and Phong shading on a coarse sphere.
//! - `mistakes.rs`: wrong versions of the terms, for the mistakes figure and the hints.
//! - `checks.rs`: the checkpoints.

mod checks;
mod figures;
pub mod frequencies;
mod mistakes;
mod plots;
pub mod practice;
pub mod scene;

use crate::t;
use anyhow::Context;
use glam::Vec3;

pub use scene::{GBuffer, Probe, Scene, Surface};

use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext, TextBlock};
use crate::mesh::Mesh;
use crate::shading::shading_vectors;
pub use figures::probe_lines;
use figures::vec_text;

/// The lesson.
pub struct BlinnPhong;

/// The default size of one panel.
const DEFAULT_SIZE: (u32, u32) = (400, 400);

/// The largest panel: 2048×2048 pixels (each panel keeps a G-buffer and several images).
const MAX_PIXELS: u64 = 2048 * 2048;

/// The numbered formulas; their meanings are in the catalogue (`lesson4-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson4", tag, text, tex);
    vec![
        f(
            "4.1",
            "La = ka·Ia",
            r"L_a = k_a \, I_a",
        ),
        f(
            "4.2",
            "Ld = kd·(I/r²)·max(0, n·l)",
            r"L_d = k_d \, \frac{I}{r^2} \, \max(0, \mathbf{n} \cdot \mathbf{l})",
        ),
        f(
            "4.3",
            "Ls = ks·(I/r²)·max(0, n·h)^p",
            r"L_s = k_s \, \frac{I}{r^2} \, \max(0, \mathbf{n} \cdot \mathbf{h})^p",
        ),
        f(
            "4.4",
            "h = (l + v)/|l + v|, l = (light − p)/|light − p|, v = (eye − p)/|eye − p|, r² = |light − p|²",
            r"\mathbf{h} = \frac{\mathbf{l} + \mathbf{v}}{\| \mathbf{l} + \mathbf{v} \|}",
        ),
        f(
            "4.5",
            "flat: c_triangle = L(p_centroid, n_face), n_face = normalize((p1 − p0) × (p2 − p0)), every pixel of the triangle",
            r"c_{\triangle} = L(\mathbf{p}_{\text{centroid}}, \mathbf{n}_{\text{face}}),\quad \mathbf{n}_{\text{face}} = \frac{(\mathbf{p}_1 - \mathbf{p}_0) \times (\mathbf{p}_2 - \mathbf{p}_0)}{\| (\mathbf{p}_1 - \mathbf{p}_0) \times (\mathbf{p}_2 - \mathbf{p}_0) \|}",
        ),
        f(
            "4.6",
            "Gouraud: ci = L(pi, ni) at each vertex, c = α·c0 + β·c1 + γ·c2 at the pixel",
            r"c_i = L(\mathbf{p}_i, \mathbf{n}_i),\quad c = \alpha\, c_0 + \beta\, c_1 + \gamma\, c_2",
        ),
        f(
            "4.7",
            "Phong: n = normalize(α·n0 + β·n1 + γ·n2), c = L(p, n) at every pixel",
            r"\mathbf{n} = \frac{\alpha\, \mathbf{n}_0 + \beta\, \mathbf{n}_1 + \gamma\, \mathbf{n}_2}{\| \alpha\, \mathbf{n}_0 + \beta\, \mathbf{n}_1 + \gamma\, \mathbf{n}_2 \|},\quad c = L(\mathbf{p}, \mathbf{n})",
        ),
    ]
}

impl Lesson for BlinnPhong {
    fn id(&self) -> &'static str {
        "lesson4"
    }
    fn name(&self) -> &'static str {
        "blinn-phong"
    }
    fn title(&self) -> String {
        t!("lesson4-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model]
    }
    fn in_one_line(&self) -> String {
        t!("lesson4-in-one-line")
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson4", formulas())
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        if size.0 as u64 * size.1 as u64 > MAX_PIXELS {
            anyhow::bail!("{}", t!("lesson4-mod-run-1", v1 = size.0, v2 = size.1, max_pixels = MAX_PIXELS));
        }
        let mesh = ctx.load_model("sphere.obj")?;
        let plane = crate::assets::mesh_in(&ctx.assets, "plane.obj").context(t!("lesson4-mod-run-2"))?;
        let model = mesh.path.display().to_string();
        let triangles = mesh.triangles.len();
        let normals_computed = mesh.normals_computed;
        let scene = Scene::course(mesh, size);
        let g = scene.render();
        let probe = scene::choose_probe(&scene, &g).ok_or_else(|| {
            anyhow::anyhow!("{}", t!("lesson4-mod-run-3", model = model, v2 = size.0, v3 = size.1))
        })?;

        let (terms_figure, ranges) = figures::terms_figure(&scene, &g);
        let figures = vec![
            terms_figure,
            figures::probe_figure(&scene, &g, &probe),
            figures::exponents_figure(&scene, &g),
            frequencies::frequencies_figure(size),
            plots::lobe_figure(size),
            plots::falloff_figure(&plane, size),
            mistakes::mistakes_figure(&scene, &g),
        ];

        let mut numbers = vec![
            Number::new(
                t!("lesson4-label-model"),
                t!(
                    "lesson4-mod-run-4",
                    model = model,
                    triangles = triangles,
                    v3 = if normals_computed { t!("lesson4-mod-run-4-computed") } else { String::new() }
                ),
            ),
            Number::new(
                t!("lesson4-mod-run-5"),
                if scene.fitted { t!("lesson4-mod-run-6") } else { t!("lesson4-mod-run-7") },
            ),
            Number::new(t!("lesson4-mod-run-8"), format!("{}x{}", size.0, size.1)),
            Number::new(t!("lesson4-label-interpolation"), t!("lesson4-label-perspective-correct")),
            Number::new(t!("lesson4-mod-run-9"), g.stats.shaded),
            Number::new(t!("lesson4-mod-run-10"), g.stats.skipped()),
        ];
        if g.bad_normals > 0 {
            numbers.push(Number::new(t!("lesson4-mod-run-11"), g.bad_normals));
        }
        let names = [
            t!("lesson4-mod-run-12"),
            t!("lesson4-mod-run-13"),
            t!("lesson4-mod-run-14"),
            t!("lesson4-label-sum"),
        ];
        for (name, r) in names.iter().zip(ranges.iter()) {
            numbers.push(Number::new(t!("lesson4-mod-run-15", name = name), r.text()));
        }
        let s = probe.surface;
        let sv = shading_vectors(s.p, scene.course.lights[0].position, scene.course.eye);
        let t = scene.light_terms(s, 0);
        numbers.extend([
            Number::new(t!("lesson4-mod-run-16"), format!("({}, {})", probe.x, probe.y)),
            Number::new(t!("lesson4-mod-run-17"), vec_text(s.p)),
            Number::new(t!("lesson4-mod-run-18"), vec_text(s.n)),
            Number::new(t!("lesson4-mod-run-19"), vec_text(sv.l)),
            Number::new(t!("lesson4-mod-run-20"), vec_text(sv.v)),
            Number::new(t!("lesson4-mod-run-21"), vec_text(sv.h)),
            Number::new(t!("lesson4-mod-run-22"), format!("{:.3}", sv.r2)),
            Number::new(
                t!("lesson4-mod-run-23"),
                format!("{}, {}, {}", vec_text(t.ambient), vec_text(t.diffuse), vec_text(t.specular)),
            ),
            Number::new(t!("lesson4-mod-run-24"), vec_text(scene.shade(s))),
        ]);
        let blocks = vec![TextBlock { title: t!("lesson4-mod-run-25"), body: worked_probe(&scene, &probe) }];
        Ok(LessonRun { figures, numbers, blocks, ..Default::default() })
    }
    fn checkpoints(&self) -> Vec<Checkpoint> {
        checks::all()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}

/// The probe's arithmetic for each light, as a student would write it out: every result is
/// computed from its factors as printed, so the printed digits multiply out.
pub fn worked_probe(scene: &Scene, probe: &Probe) -> String {
    use crate::lessons::shown::{self, vec_fixed, vec_value, Shown};
    let vt = |v: &[Shown; 3]| shown::vec_text(v);
    let s = probe.surface;
    let m = scene.course.material;
    let mut out = t!(
        "lesson4-mod-worked-probe-1",
        v1 = vec_text(s.p),
        v2 = vec_text(s.n),
        v3 = vec_text(scene.course.eye)
    ) + "\n";
    let mut total = Vec3::ZERO;
    let ia = Shown::sig(scene.course.ambient.x);
    let ka = [m.ka.x, m.ka.y, m.ka.z].map(Shown::sig);
    let kd = vec_fixed(m.kd, 3);
    let ks = vec_fixed(m.ks, 4);
    let p = Shown::sig(m.p);
    for (k, light) in scene.course.lights.iter().enumerate() {
        let sv = shading_vectors(s.p, light.position, scene.course.eye);
        let intensity = Shown::sig(light.intensity.x);
        let r2 = Shown::fixed(sv.r2, 3);
        let falloff = Shown::fixed(intensity.value / r2.value, 5);
        let nl = Shown::fixed(s.n.dot(sv.l), 5);
        let nl_plus = Shown::fixed(nl.value.max(0.0), 5);
        let nh = Shown::fixed(s.n.dot(sv.h), 6);
        let power = Shown::fixed(nh.value.max(0.0).powf(m.p), 5);
        let la = vec_fixed(vec_value(&ka) * ia.value, 3);
        let ld = vec_fixed(vec_value(&kd) * falloff.value * nl_plus.value, 3);
        let ls = vec_fixed(vec_value(&ks) * falloff.value * power.value, 3);
        let sum = vec_fixed(vec_value(&la) + vec_value(&ld) + vec_value(&ls), 3);
        total += vec_value(&sum);
        out += &format!(
            "\n{}\n  l = {}   r² = {r2}   I/r² = {intensity}/{r2} = {falloff}\n  \
             v = {}   h = normalize(l + v) = {}\n  \
             (4.1) La = ka·Ia = {}·{ia} = {}\n  \
             (4.2) n·l = {nl}   Ld = kd·(I/r²)·max(0, n·l) = {}·{falloff}·{nl_plus} = {}\n  \
             (4.3) n·h = {nh}   (n·h)^p = {nh}^{p} = {power}   Ls = ks·(I/r²)·(n·h)^p = {}·{falloff}·{power} = {}\n  \
             {}\n",
            t!(
                "lesson4-mod-worked-probe-light",
                k = k + 1,
                position = vec_text(light.position),
                intensity = intensity
            ),
            vec_text(sv.l),
            vec_text(sv.v),
            vec_text(sv.h),
            vt(&ka),
            vt(&la),
            vt(&kd),
            vt(&ld),
            vt(&ks),
            vt(&ls),
            t!(
                "lesson4-mod-worked-probe-light-sum",
                k = k + 1,
                la = vt(&la),
                ld = vt(&ld),
                ls = vt(&ls),
                sum = vt(&sum)
            ),
        );
    }
    let total = vec_fixed(total, 3);
    let bytes = vec_fixed(vec_value(&total) * 255.0, 1);
    out += &format!(
        "\n{}\n  {}\n",
        t!("lesson4-mod-worked-probe-total", total = vt(&total)),
        t!("lesson4-mod-worked-probe-bytes", total = vt(&total), bytes = vt(&bytes))
    );
    out
}

/// The summed shading of `mesh` in the lesson's scene at `size`, without overlays: the frame
/// the rasterizer writes (used by the golden-image test).
pub fn sum_image(mesh: Mesh, size: (u32, u32)) -> image::RgbaImage {
    let g = Scene::course(mesh, size).render();
    image::DynamicImage::ImageRgb8(g.framebuffer.to_image()).to_rgba8()
}
