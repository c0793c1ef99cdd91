//! Lesson 6: bump mapping with the TBN matrix. The course's recipe (a height map, its
//! differences dU and dV, and a frame built from the normal alone), and the proper frame from
//! the uv layout, side by side on the same render.
//!
//! - `scene.rs`: the render (one pass that keeps p, n, uv and the vertex tangent per pixel) and
//!   the per-pixel bump step, both calling `src/tangent.rs`;
//! - `figures.rs`: the pictures of the height map, the normals and the shading;
//! - `frames.rs`: the pictures that compare the two frames;
//! - `checks.rs`: the checkpoints.

pub mod checks;
pub mod figures;
pub mod frames;
pub mod practice;
pub mod scene;

use anyhow::Context;

use crate::figure::format_number;
use crate::games101::COURSE;
use crate::lesson::{
    Checkpoint, Lesson, LessonRun, Number, RunContext, StaticExplanation as Explanation,
    StaticFormula as Formula, TextBlock,
};
use crate::tangent::height;
use crate::texture::Texture;

use figures::{height_range, v3};
use frames::frame_stats;
use scene::{angle_degrees, course_t_tilt_degrees, probe_pixel, rasterize, TangentFrame, DEFAULT_SIZE};

/// The lesson.
pub struct BumpMapping;

const FORMULAS: &[Formula] = &[
    Formula {
        tag: "6.1",
        text: "h(u, v) = |RGB(u, v)| = √(R² + G² + B²), each channel on the 0–255 scale",
        tex: r"h(u,v) = \left| \mathrm{RGB}(u,v) \right| = \sqrt{R^2 + G^2 + B^2}",
        meaning: "The height is the length of the nearest texel's colour, as the course reads it: 0 for black, 255·√3 ≈ 441.7 for white.",
    },
    Formula {
        tag: "6.2",
        text: "dU = kh·kn·(h(u + 1/W, v) − h(u, v)),  dV = kh·kn·(h(u, v + 1/H) − h(u, v))",
        tex: r"dU = k_h k_n \left( h\left(u + \frac{1}{W}, v\right) - h(u,v) \right), \quad dV = k_h k_n \left( h\left(u, v + \frac{1}{H}\right) - h(u,v) \right)",
        meaning: "How much the height rises one texel further along u and along v (W × H: the map's size in texels; h is the height), scaled by kh·kn = 0.2·0.1 = 0.02.",
    },
    Formula {
        tag: "6.3",
        text: "ln = (−dU, −dV, 1),  n' = normalize(TBN · ln) = normalize(−dU·t − dV·b + n),  TBN = [t b n] (columns)",
        tex: r"l_n = (-dU, -dV, 1), \quad n' = \mathrm{normalize}(\mathrm{TBN}\, l_n) = \mathrm{normalize}(-dU\, t - dV\, b + n), \quad \mathrm{TBN} = [\, t \;\; b \;\; n \,]",
        meaning: "In the tangent frame the bumped normal leans away from the uphill side; TBN, with t, b, n as its columns, takes it to view space.",
    },
    Formula {
        tag: "6.4",
        text: "course: t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)),  b = n × t,  for the view-space n = (x, y, z)",
        tex: r"t = \left( \frac{xy}{\sqrt{x^2+z^2}}, \sqrt{x^2+z^2}, \frac{zy}{\sqrt{x^2+z^2}} \right), \quad b = n \times t",
        meaning: "The course's frame from the normal alone: it knows nothing of the uv layout, depends on the camera, and divides by zero where x = z = 0 (tutor then uses t = +x).",
    },
    Formula {
        tag: "6.5",
        text: "course: |t| = 1 but t·n = 2y·√(x²+z²), so t leaves the tangent plane by asin(2y·√(x²+z²)); t = ±n at |y| = 1/√2",
        tex: r"\left| t \right| = 1, \quad t \cdot n = 2y\sqrt{x^2+z^2}",
        meaning: "The course's t is a tangent only where y = 0; it tilts out of the surface by twice the view-space latitude (up to 45°), and at 45° it lies on n, b = 0 and the bumps vanish. A minus sign on its middle component would fix that.",
    },
    Formula {
        tag: "6.6",
        text: "[t b] = [e1 e2]·[Δuv1 Δuv2]⁻¹:  t = (Δv2·e1 − Δv1·e2)/d,  b = (Δu1·e2 − Δu2·e1)/d,  d = Δu1·Δv2 − Δu2·Δv1; summed per vertex",
        tex: r"t = \frac{\Delta v_2\, e_1 - \Delta v_1\, e_2}{\Delta u_1 \Delta v_2 - \Delta u_2 \Delta v_1}, \quad b = \frac{\Delta u_1\, e_2 - \Delta u_2\, e_1}{\Delta u_1 \Delta v_2 - \Delta u_2 \Delta v_1}",
        meaning: "t and b are the directions in which u and v grow on the surface (∂p/∂u, ∂p/∂v), from a triangle's edges e1, e2 and their uv differences; each vertex sums those of its triangles.",
    },
    Formula {
        tag: "6.7",
        text: "t' = normalize(t − (n·t)·n),  b' = ±(n × t') (the sign of the summed b),  TBN = [t' b' n] orthonormal",
        tex: r"t' = \frac{t - (n \cdot t)\, n}{\left| t - (n \cdot t)\, n \right|}, \quad b' = \pm\, n \times t', \quad \mathrm{TBN} = [\, t' \;\; b' \;\; n \,]",
        meaning: "Gram-Schmidt against the vertex normal; the sign keeps mirrored uvs mirrored. The vertex t goes to view space with the model-view matrix, is interpolated, and this is repeated per pixel.",
    },
];

const STEPS: &[&str] = &[
    "Rasterize the model as in lessons 1–3: per pixel the view-space position p, the normal n, the uv and — for the uv frame — the vertex tangent (t, w), all interpolated perspective-correctly.",
    "(6.1) Read the height at uv, one texel to the right (u + 1/W) and one texel up (v + 1/H), W × H the map's size.",
    "(6.2) dU and dV: the rises, times kh·kn.",
    "Build a tangent frame: the course's from n alone (6.4), or the one from the uv layout — per triangle (6.6), summed at each vertex, orthonormalized (6.7), carried to view space with the model-view matrix, interpolated and orthonormalized again per pixel.",
    "(6.3) n' = normalize(TBN·(−dU, −dV, 1)), TBN with t, b, n as its columns.",
    "Shade with n' instead of n (Blinn-Phong, lesson 4). The surface does not move: the outline stays smooth (moving it is lesson 7).",
];

const LOOK_FOR: &[&str] = &[
    "Height map: flat regions (brick faces, mortar) give dU = dV = 0 and leave n alone; only the slopes between them tilt the normal.",
    "Normals: the bumped pictures differ from the smooth one only where the map has slopes; the uv frame leans a vertical mortar edge (h changes along u) sideways, the course's frame leans it up or down — turned by about 90°.",
    "Frames: the course's t (red) follows the view-space meridian and leans out of the surface toward n; the uv frame's t runs where u grows, along the rows of bricks.",
    "Bands at view-space latitude ±45° (|n_y| = 0.707): the course's t = ±n and b = 0 there, so the bumps disappear in its pictures — bright in the middle panel of the angle figure, outlined in the zoom.",
    "x = z = 0 (n = ±y in view space): on a sphere seen in perspective it sits at the top and bottom of the outline or just behind it; the cyan marks show where the course divides by almost zero.",
];

impl Lesson for BumpMapping {
    fn id(&self) -> &'static str {
        "lesson6"
    }
    fn name(&self) -> &'static str {
        "bump"
    }
    fn title(&self) -> String {
        "Bump mapping with the TBN matrix".into()
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture, crate::lesson::Input::HeightMap]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation {
            summary: "Bump mapping makes a smooth surface look rough without moving it: a height map h(u, v) says how the surface would rise, its differences along u and v say which way it would lean, and the normal is tilted that way before shading. The tilt is written in a tangent frame — t along u, b along v, n out of the surface — and the matrix TBN = [t b n] takes it to view space. The course builds t from the normal alone, a shortcut: it ignores the uv layout, so bumps come out turned against the texture, it is not even perpendicular to n away from the equator, and it divides by zero where x = z = 0. This lesson follows the course's steps exactly (kh = 0.2, kn = 0.1, h = |RGB| on the 0–255 scale) and then builds the frame properly from each triangle's uv derivatives, showing both side by side.",
            steps: STEPS,
            formulas: FORMULAS,
            look_for: LOOK_FOR,
        }
        .into()
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let mesh = ctx.load_model("sphere.obj")?;
        let uvs = mesh.require_uvs("lesson 6 (bump mapping)")?.to_vec();
        let map = ctx.load_height_map("bricks_height.png")?;
        let texture = match &ctx.texture {
            Some(path) => Some(Texture::load(path).context("--texture could not be read")?),
            None => None,
        };
        let size = ctx.size_or(DEFAULT_SIZE);
        let samples = rasterize(&mesh, &uvs, size);
        let probe = probe_pixel(&samples, &map);
        let probe_sample = probe.and_then(|(x, y)| samples.at(x, y)).copied();
        let stats = frame_stats(&samples, &map);
        let (lo, hi) = height_range(&map);

        let mut numbers = vec![
            Number::new(
                "model",
                format!(
                    "{} ({} triangles, {} visible pixels at {}×{})",
                    mesh.path.display(),
                    mesh.triangles.len(),
                    samples.covered(),
                    size.0,
                    size.1
                ),
            ),
            Number::new(
                "height map",
                format!(
                    "{}×{} texels, h = |RGB| from {} to {} (0–255 scale)",
                    map.width,
                    map.height,
                    format_number(lo),
                    format_number(hi)
                ),
            ),
            Number::new(
                "kh, kn, kh·kn",
                format!("{}, {}, {}", COURSE.kh, COURSE.kn, format_number(COURSE.kh * COURSE.kn)),
            ),
            Number::new(
                "kd",
                if texture.is_some() {
                    "from --texture".to_string()
                } else {
                    "the course's vertex colour (148, 121, 92)/255".to_string()
                },
            ),
        ];
        if samples.skipped_uv_triangles > 0 {
            numbers.push(Number::new(
                "triangles with degenerate uvs (no tangent)",
                samples.skipped_uv_triangles,
            ));
        }
        let mut blocks = Vec::new();
        if let (Some((px, py)), Some(s)) = (probe, probe_sample) {
            let (d_u, d_v) = s.slopes(&map);
            let (c, u) = (s.tbn(TangentFrame::Course), s.tbn(TangentFrame::UvDerivatives));
            let (nc, nu) = (
                s.bumped_normal(&map, TangentFrame::Course),
                s.bumped_normal(&map, TangentFrame::UvDerivatives),
            );
            numbers.extend([
                Number::new(
                    "probe pixel (x, y up)",
                    format!(
                        "({px}, {py}), uv ({:.4}, {:.4}), h = {}",
                        s.uv.x,
                        s.uv.y,
                        format_number(height(&map, s.uv))
                    ),
                ),
                Number::new("probe dU, dV", format!("{d_u:.4}, {d_v:.4}")),
                Number::new("probe n (interpolated)", v3(s.n)),
                Number::new("probe course t, b", format!("{}, {}", v3(c.x_axis), v3(c.y_axis))),
                Number::new("probe uv-frame t, b", format!("{}, {}", v3(u.x_axis), v3(u.y_axis))),
                Number::new("probe n' (course, uv frame)", format!("{}, {}", v3(nc), v3(nu))),
                Number::new("probe angle(n' course, n' uv)", format!("{:.1}°", angle_degrees(nc, nu))),
            ]);
            let row = |name: &str, m: glam::Mat3| {
                format!("{name:<10} t = {:<24} b = {:<24} n = {}", v3(m.x_axis), v3(m.y_axis), v3(m.z_axis))
            };
            blocks.push(TextBlock {
                title: format!("The probe pixel ({px}, {py}): both frames and the bumped normal"),
                body: [
                    row("course", c),
                    row("uv frame", u),
                    format!("course: t·n = {:.3} (6.5: 2y·√(x²+z²) = {:.3}), tilt out of the surface {:.1}°, |b| = {:.3}", c.x_axis.dot(s.n), 2.0 * s.n.y * (s.n.x * s.n.x + s.n.z * s.n.z).sqrt(), course_t_tilt_degrees(s.n), c.y_axis.length()),
                    format!("ln = (−dU, −dV, 1) = ({:.4}, {:.4}, 1)", -d_u, -d_v),
                    format!("n' = normalize(TBN·ln): course {}   uv frame {}", v3(nc), v3(nu)),
                ]
                .join("\n"),
            });
        } else {
            numbers.push(Number::new("probe", "no visible pixel faces the camera"));
        }
        numbers.extend([
            Number::new(
                "angle(t course, t uv) mean / max",
                format!("{:.1}° / {:.1}°", stats.mean_t_angle, stats.max_t_angle),
            ),
            Number::new(
                "course t out of the surface mean / max",
                format!("{:.1}° / {:.1}°", stats.mean_tilt, stats.max_tilt),
            ),
            Number::new(
                "angle(n' course, n' uv) mean / max",
                format!("{:.1}° / {:.1}°", stats.mean_n_angle, stats.max_n_angle),
            ),
            Number::new("pixels near x = z = 0 (√(x²+z²) < 0.1)", stats.near_pole),
        ]);

        let mut figs = vec![figures::height_map_figure(&map, probe_sample.map(|s| s.uv))];
        if let Some(s) = &probe_sample {
            figs.push(figures::differences_figure(&map, s));
        }
        figs.push(figures::normals_figure(&samples, &map, probe));
        figs.push(frames::frames_figure(&samples, texture.as_ref(), probe));
        figs.push(frames::angle_figure(&samples, &map, &stats));
        figs.extend(frames::collapse_zoom_figure(&samples, &map));
        figs.push(figures::shading_figure(&samples, &map, texture.as_ref()));
        Ok(LessonRun { figures: figs, numbers, blocks, ..Default::default() })
    }

    fn checkpoints(&self) -> Vec<Checkpoint> {
        checks::all()
    }

    fn exercise(&self) -> crate::practice::Exercise {
        practice::exercise()
    }
}
