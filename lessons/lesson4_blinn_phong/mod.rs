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

use anyhow::Context;
use glam::Vec3;

pub use scene::{GBuffer, Probe, Scene, Surface};

use crate::lesson::{
    Checkpoint, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula, TextBlock,
};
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

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "4.1",
        text: "La = ka·Ia",
        tex: r"L_a = k_a \, I_a",
        meaning: "Ambient: a constant stand-in for light bounced around the scene; it depends on neither the light's \
                  position nor the normal.",
    },
    Formula {
        tag: "4.2",
        text: "Ld = kd·(I/r²)·max(0, n·l)",
        tex: r"L_d = k_d \, \frac{I}{r^2} \, \max(0, \mathbf{n} \cdot \mathbf{l})",
        meaning: "Diffuse (Lambert): the light reaching p, I/r² with r the distance to the light, times the cosine \
                  between the normal and the direction to the light, clamped at 0 for a light behind the surface.",
    },
    Formula {
        tag: "4.3",
        text: "Ls = ks·(I/r²)·max(0, n·h)^p",
        tex: r"L_s = k_s \, \frac{I}{r^2} \, \max(0, \mathbf{n} \cdot \mathbf{h})^p",
        meaning: "Specular: the same falloff times the cosine between n and the half vector, raised to p; it is \
                  largest (ks·I/r²) where n = h, and a larger p makes the highlight smaller.",
    },
    Formula {
        tag: "4.4",
        text: "h = (l + v)/|l + v|, l = (light − p)/|light − p|, v = (eye − p)/|eye − p|, r² = |light − p|²",
        tex: r"\mathbf{h} = \frac{\mathbf{l} + \mathbf{v}}{\| \mathbf{l} + \mathbf{v} \|}",
        meaning: "The half vector, halfway between the unit directions to the light and to the eye: n = h exactly \
                  when the surface would mirror the light into the eye.",
    },
    Formula {
        tag: "4.5",
        text: "flat: c_triangle = L(p_centroid, n_face), n_face = normalize((p1 − p0) × (p2 − p0)), every pixel of the triangle",
        tex: r"c_{\triangle} = L(\mathbf{p}_{\text{centroid}}, \mathbf{n}_{\text{face}}),\quad \mathbf{n}_{\text{face}} = \frac{(\mathbf{p}_1 - \mathbf{p}_0) \times (\mathbf{p}_2 - \mathbf{p}_0)}{\| (\mathbf{p}_1 - \mathbf{p}_0) \times (\mathbf{p}_2 - \mathbf{p}_0) \|}",
        meaning: "Flat shading evaluates the light L = La + Ld + Ls once per triangle, with the normal of its plane: \
                  every facet shows one colour.",
    },
    Formula {
        tag: "4.6",
        text: "Gouraud: ci = L(pi, ni) at each vertex, c = α·c0 + β·c1 + γ·c2 at the pixel",
        tex: r"c_i = L(\mathbf{p}_i, \mathbf{n}_i),\quad c = \alpha\, c_0 + \beta\, c_1 + \gamma\, c_2",
        meaning: "Gouraud shading evaluates L at the vertices, with the vertex normals, and interpolates the colours: \
                  the colour inside a triangle never exceeds its brightest vertex, so a highlight smaller than the \
                  triangles is lost.",
    },
    Formula {
        tag: "4.7",
        text: "Phong: n = normalize(α·n0 + β·n1 + γ·n2), c = L(p, n) at every pixel",
        tex: r"\mathbf{n} = \frac{\alpha\, \mathbf{n}_0 + \beta\, \mathbf{n}_1 + \gamma\, \mathbf{n}_2}{\| \alpha\, \mathbf{n}_0 + \beta\, \mathbf{n}_1 + \gamma\, \mathbf{n}_2 \|},\quad c = L(\mathbf{p}, \mathbf{n})",
        meaning: "Phong shading (not the Phong reflection model) interpolates the normal, re-normalizes it and \
                  evaluates L at every pixel: what the course's fragment shader and the rest of this lesson do.",
    },
];

const EXPLANATION: Explanation = Explanation {
    summary: "Blinn-Phong splits the light leaving a surface point into three terms: an ambient constant that \
              stands in for light bounced around the scene (4.1), a diffuse term that depends only on the angle \
              between the normal and the light and falls off with the squared distance to it (4.2), and a \
              specular highlight, largest where the normal lines up with the half vector between the light and \
              the eye (4.3, 4.4). The rasterizer hands the fragment shader each pixel's interpolated view-space \
              position p and its interpolated normal, re-normalized (perspective-correct here; the course \
              interpolates naively), and src/shading.rs evaluates the terms there, for each light, and adds them. \
              The scene is the course's: eye (0, 0, 10), lights at (20, 20, 20) and (−20, 20, 0) of intensity \
              500, ka = 0.005, kd = (148, 121, 92)/255, ks = 0.7937, p = 150, ambient intensity 10. Two quirks of \
              the course's framework are kept so the numbers match the assignment: the lights and the eye are \
              given as view-space numbers and used against the view-space p without being transformed (so the \
              'eye' at (0, 0, 10) is not the camera, which sits at the view-space origin; v is a few degrees off \
              the true direction to the camera), and the ambient is added once per light, twice in all.",
    steps: &[
        "Rasterize the model; for every pixel take p, the interpolated view-space position, and n = \
         normalize(interpolated normal) (interpolated unit normals are shorter than 1 between vertices).",
        "For each light: l = (light − p)/|light − p|, r² = |light − p|², v = (eye − p)/|eye − p| (4.4).",
        "(4.1) La = ka·Ia: no vectors at all.",
        "(4.2) Ld = kd·(I/r²)·max(0, n·l): zero where the light is behind the surface.",
        "(4.4) h = normalize(l + v), then (4.3) Ls = ks·(I/r²)·max(0, n·h)^p.",
        "Add La + Ld + Ls over the lights (the course adds La inside the loop, once per light), scale by 255 and \
         clamp.",
        "Where to evaluate it: once per triangle (flat, (4.5)), once per vertex with the colours interpolated \
         (Gouraud, (4.6)), or once per pixel with the normal interpolated (Phong shading, (4.7)) — the last is what \
         the course's fragment shader does.",
        "Note: (4.3) has no n·l > 0 factor. With the eye in front and a light just behind the horizon, h can \
         still face out: for l = (0.6, 0, −0.8) and v = (0, 0, 1), n·h = 0.32, a factor 10⁻⁵ for p = 10 and \
         10⁻⁷⁵ for p = 150. Many renderers multiply Ls by (n·l > 0); the course does not.",
    ],
    formulas: FORMULAS,
    look_for: &[
        "Terms: the ambient is flat (0.1 = 2·ka·Ia everywhere); the diffuse is brightest where n faces a light and \
         0 past the terminator; the specular is two small spots, one per light; the sum is what the frame shows.",
        "Probe: h lies halfway between l and v; n·h close to 1 is why the probe is bright in the specular. v looks \
         short on the camera view because it points almost at the camera: the side view shows its length.",
        "Exponents: the peak stays ks·I/r² for every p; only the size of the highlight changes, with θ½ = \
         acos(0.5^(1/p)) (21° for p = 10, 5.5° for p = 150).",
        "Falloff: on the plane the measured falloff lies on I/r², a quarter at twice the distance, not on I/r.",
        "Frequencies: flat shading shows the facets; Gouraud is smooth but its highlight is only as bright as the \
         brightest vertex, so on the coarse sphere it is dim or gone; Phong shading finds the full peak ks·I/r² \
         between the vertices.",
        "Mistakes: no max(0, ·) darkens below the ambient; I/r and an unnormalized h wash out to white; Phong's \
         reflect vector with the same p makes a smaller highlight.",
    ],
};

impl Lesson for BlinnPhong {
    fn id(&self) -> &'static str {
        "lesson4"
    }
    fn name(&self) -> &'static str {
        "blinn-phong"
    }
    fn title(&self) -> String {
        "The Blinn-Phong terms".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        EXPLANATION.into()
    }
    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let size = ctx.size_or(DEFAULT_SIZE);
        if size.0 as u64 * size.1 as u64 > MAX_PIXELS {
            anyhow::bail!(
                "--size {}x{} is too large for lesson4, which draws about twenty panels of that size; use at most \
                 {MAX_PIXELS} pixels per panel, e.g. --size 2048x2048",
                size.0,
                size.1
            );
        }
        let mesh = ctx.load_model("sphere.obj")?;
        let plane = crate::assets::mesh_in(&ctx.assets, "plane.obj")
            .context("the falloff figure needs assets/plane.obj")?;
        let model = mesh.path.display().to_string();
        let triangles = mesh.triangles.len();
        let normals_computed = mesh.normals_computed;
        let scene = Scene::course(mesh, size);
        let g = scene.render();
        let probe = scene::choose_probe(&scene, &g).ok_or_else(|| {
            anyhow::anyhow!(
                "{model} covers no pixel of the {}x{} image; try a larger --size or another --model",
                size.0,
                size.1
            )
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
                "model",
                format!(
                    "{model} ({triangles} triangles{})",
                    if normals_computed { ", normals computed" } else { "" }
                ),
            ),
            Number::new(
                "model matrix",
                if scene.fitted {
                    "fitted into the unit sphere, then rotate_y(140°)·scale(2.5)"
                } else {
                    "rotate_y(140°)·scale(2.5), as the course"
                },
            ),
            Number::new("image (per panel)", format!("{}x{}", size.0, size.1)),
            Number::new("interpolation", "perspective-correct"),
            Number::new("fragments shaded", g.stats.shaded),
            Number::new("triangles skipped", g.stats.skipped()),
        ];
        if g.bad_normals > 0 {
            numbers.push(Number::new("fragments with a zero or non-finite normal (unshaded)", g.bad_normals));
        }
        let names = ["La (both lights)", "Ld (both lights)", "Ls (both lights)", "sum"];
        for (name, r) in names.iter().zip(ranges.iter()) {
            numbers.push(Number::new(format!("{name}: red min … max"), r.text()));
        }
        let s = probe.surface;
        let sv = shading_vectors(s.p, scene.course.lights[0].position, scene.course.eye);
        let t = scene.light_terms(s, 0);
        numbers.extend([
            Number::new("probe pixel (x, y from the bottom)", format!("({}, {})", probe.x, probe.y)),
            Number::new("probe p (view space)", vec_text(s.p)),
            Number::new("probe n", vec_text(s.n)),
            Number::new("probe l (light 1)", vec_text(sv.l)),
            Number::new("probe v", vec_text(sv.v)),
            Number::new("probe h", vec_text(sv.h)),
            Number::new("probe r² (light 1)", format!("{:.3}", sv.r2)),
            Number::new(
                "probe La, Ld, Ls of light 1 (RGB)",
                format!("{}, {}, {}", vec_text(t.ambient), vec_text(t.diffuse), vec_text(t.specular)),
            ),
            Number::new("probe shaded, both lights (RGB)", vec_text(scene.shade(s))),
        ]);
        let blocks = vec![TextBlock {
            title: "At the probe, term by term".into(),
            body: worked_probe(&scene, &probe),
        }];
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
    let mut out =
        format!("p = {}   n = {}   eye = {}\n", vec_text(s.p), vec_text(s.n), vec_text(scene.course.eye));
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
            "\nlight {} at {}, I = {intensity}\n  l = {}   r² = {r2}   I/r² = {intensity}/{r2} = {falloff}\n  \
             v = {}   h = normalize(l + v) = {}\n  \
             (4.1) La = ka·Ia = {}·{ia} = {}\n  \
             (4.2) n·l = {nl}   Ld = kd·(I/r²)·max(0, n·l) = {}·{falloff}·{nl_plus} = {}\n  \
             (4.3) n·h = {nh}   (n·h)^p = {nh}^{p} = {power}   Ls = ks·(I/r²)·(n·h)^p = {}·{falloff}·{power} = {}\n  \
             light {}: La + Ld + Ls = {} + {} + {} = {}\n",
            k + 1,
            vec_text(light.position),
            vec_text(sv.l),
            vec_text(sv.v),
            vec_text(sv.h),
            vt(&ka),
            vt(&la),
            vt(&kd),
            vt(&ld),
            vt(&ks),
            vt(&ls),
            k + 1,
            vt(&la),
            vt(&ld),
            vt(&ls),
            vt(&sum),
        );
    }
    let total = vec_fixed(total, 3);
    let bytes = vec_fixed(vec_value(&total) * 255.0, 1);
    out += &format!(
        "\nsum over both lights (ambient twice) = {}\n  in 8-bit steps {}·255 = {}\n",
        vt(&total),
        vt(&total),
        vt(&bytes)
    );
    out
}

/// The summed shading of `mesh` in the lesson's scene at `size`, without overlays: the frame
/// the rasterizer writes (used by the golden-image test).
pub fn sum_image(mesh: Mesh, size: (u32, u32)) -> image::RgbaImage {
    let g = Scene::course(mesh, size).render();
    image::DynamicImage::ImageRgb8(g.framebuffer.to_image()).to_rgba8()
}
