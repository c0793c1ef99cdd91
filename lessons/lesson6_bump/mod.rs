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

use crate::t;
use anyhow::Context;

use crate::figure::format_number;
use crate::games101::COURSE;
use crate::lesson::{Checkpoint, Explanation, Formula, Lesson, LessonRun, Number, RunContext, TextBlock};
use crate::tangent::height;
use crate::texture::Texture;

use figures::{height_range, v3};
use frames::frame_stats;
use scene::{angle_degrees, course_t_tilt_degrees, probe_pixel, rasterize, TangentFrame, DEFAULT_SIZE};

/// The lesson.
pub struct BumpMapping;

/// The numbered formulas; their meanings are in the catalogue (`lesson6-formula-…-meaning`).
fn formulas() -> Vec<Formula> {
    let f = |tag, text, tex| Formula::in_catalogue("lesson6", tag, text, tex);
    vec![
        f(
            "6.1",
            "h(u, v) = |RGB(u, v)| = √(R² + G² + B²), each channel on the 0–255 scale",
            r"h(u,v) = \left| \mathrm{RGB}(u,v) \right| = \sqrt{R^2 + G^2 + B^2}",
        ),
        f(
            "6.2",
            "dU = kh·kn·(h(u + 1/W, v) − h(u, v)),  dV = kh·kn·(h(u, v + 1/H) − h(u, v))",
            r"dU = k_h k_n \left( h\left(u + \frac{1}{W}, v\right) - h(u,v) \right), \quad dV = k_h k_n \left( h\left(u, v + \frac{1}{H}\right) - h(u,v) \right)",
        ),
        f(
            "6.3",
            "ln = (−dU, −dV, 1),  n' = normalize(TBN · ln) = normalize(−dU·t − dV·b + n),  TBN = [t b n] (columns)",
            r"l_n = (-dU, -dV, 1), \quad n' = \mathrm{normalize}(\mathrm{TBN}\, l_n) = \mathrm{normalize}(-dU\, t - dV\, b + n), \quad \mathrm{TBN} = [\, t \;\; b \;\; n \,]",
        ),
        f(
            "6.4",
            "course: t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)),  b = n × t,  for the view-space n = (x, y, z)",
            r"t = \left( \frac{xy}{\sqrt{x^2+z^2}}, \sqrt{x^2+z^2}, \frac{zy}{\sqrt{x^2+z^2}} \right), \quad b = n \times t",
        ),
        f(
            "6.5",
            "course: |t| = 1 but t·n = 2y·√(x²+z²), so t leaves the tangent plane by asin(2y·√(x²+z²)); t = ±n at |y| = 1/√2",
            r"\left| t \right| = 1, \quad t \cdot n = 2y\sqrt{x^2+z^2}",
        ),
        f(
            "6.6",
            "[t b] = [e1 e2]·[Δuv1 Δuv2]⁻¹:  t = (Δv2·e1 − Δv1·e2)/d,  b = (Δu1·e2 − Δu2·e1)/d,  d = Δu1·Δv2 − Δu2·Δv1; summed per vertex",
            r"t = \frac{\Delta v_2\, e_1 - \Delta v_1\, e_2}{\Delta u_1 \Delta v_2 - \Delta u_2 \Delta v_1}, \quad b = \frac{\Delta u_1\, e_2 - \Delta u_2\, e_1}{\Delta u_1 \Delta v_2 - \Delta u_2 \Delta v_1}",
        ),
        f(
            "6.7",
            "t' = normalize(t − (n·t)·n),  b' = ±(n × t') (the sign of the summed b),  TBN = [t' b' n] orthonormal",
            r"t' = \frac{t - (n \cdot t)\, n}{\left| t - (n \cdot t)\, n \right|}, \quad b' = \pm\, n \times t', \quad \mathrm{TBN} = [\, t' \;\; b' \;\; n \,]",
        ),
    ]
}

impl Lesson for BumpMapping {
    fn id(&self) -> &'static str {
        "lesson6"
    }
    fn name(&self) -> &'static str {
        "bump"
    }
    fn title(&self) -> String {
        t!("lesson6-title")
    }
    fn inputs(&self) -> &'static [crate::lesson::Input] {
        &[crate::lesson::Input::Model, crate::lesson::Input::Texture, crate::lesson::Input::HeightMap]
    }
    fn explanation(&self) -> crate::lesson::Explanation {
        Explanation::in_catalogue("lesson6", formulas())
    }

    fn run(&self, ctx: &RunContext) -> anyhow::Result<LessonRun> {
        let mesh = ctx.load_model("sphere.obj")?;
        let uvs = mesh.require_uvs(&t!("lesson6-mod-run-1"))?.to_vec();
        let map = ctx.load_height_map("bricks_height.png")?;
        let texture = match &ctx.texture {
            Some(path) => Some(Texture::load(path).context(t!("lesson6-mod-run-2"))?),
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
                t!("lesson6-label-model"),
                t!(
                    "lesson6-mod-run-3",
                    v1 = mesh.path.display(),
                    v2 = mesh.triangles.len(),
                    v3 = samples.covered(),
                    v4 = size.0,
                    v5 = size.1
                ),
            ),
            Number::new(
                t!("lesson6-mod-run-4"),
                t!(
                    "lesson6-mod-run-5",
                    width = map.width,
                    height = map.height,
                    v3 = format_number(lo),
                    v4 = format_number(hi)
                ),
            ),
            Number::new(
                t!("lesson6-mod-run-6"),
                format!("{}, {}, {}", COURSE.kh, COURSE.kn, format_number(COURSE.kh * COURSE.kn)),
            ),
            Number::new(
                "kd",
                if texture.is_some() { t!("lesson6-mod-run-7") } else { t!("lesson6-mod-run-8") },
            ),
        ];
        if samples.skipped_uv_triangles > 0 {
            numbers.push(Number::new(t!("lesson6-mod-run-9"), samples.skipped_uv_triangles));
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
                    t!("lesson6-mod-run-10"),
                    t!(
                        "lesson6-mod-run-11",
                        px = px,
                        py = py,
                        u = format!("{:.4}", s.uv.x),
                        v = format!("{:.4}", s.uv.y),
                        h = format_number(height(&map, s.uv))
                    ),
                ),
                Number::new(t!("lesson6-mod-run-12"), format!("{d_u:.4}, {d_v:.4}")),
                Number::new(t!("lesson6-mod-run-13"), v3(s.n)),
                Number::new(t!("lesson6-mod-run-14"), format!("{}, {}", v3(c.x_axis), v3(c.y_axis))),
                Number::new(t!("lesson6-mod-run-15"), format!("{}, {}", v3(u.x_axis), v3(u.y_axis))),
                Number::new(t!("lesson6-mod-run-16"), format!("{}, {}", v3(nc), v3(nu))),
                Number::new(t!("lesson6-mod-run-17"), format!("{:.1}°", angle_degrees(nc, nu))),
            ]);
            let row = |name: &str, m: glam::Mat3| {
                t!(
                    "lesson6-mod-run-18",
                    name = crate::i18n::pad(name, 10),
                    v2 = format!("{:<24}", v3(m.x_axis)),
                    v3 = format!("{:<24}", v3(m.y_axis)),
                    v4 = v3(m.z_axis)
                )
            };
            blocks.push(TextBlock {
                title: t!("lesson6-mod-run-19", px = px, py = py),
                body: [
                    row(&t!("lesson6-label-course"), c),
                    row(&t!("lesson6-mod-run-20"), u),
                    t!(
                        "lesson6-mod-run-21",
                        v1 = format!("{:.3}", c.x_axis.dot(s.n)),
                        v2 = format!("{:.3}", 2.0 * s.n.y * (s.n.x * s.n.x + s.n.z * s.n.z).sqrt()),
                        v3 = format!("{:.1}", course_t_tilt_degrees(s.n)),
                        v4 = format!("{:.3}", c.y_axis.length())
                    ),
                    t!("lesson6-mod-run-22", v1 = format!("{:.4}", -d_u), v2 = format!("{:.4}", -d_v)),
                    t!("lesson6-mod-run-23", v1 = v3(nc), v2 = v3(nu)),
                ]
                .join("\n"),
            });
        } else {
            numbers.push(Number::new(t!("lesson6-label-probe"), t!("lesson6-mod-run-24")));
        }
        numbers.extend([
            Number::new(
                t!("lesson6-mod-run-25"),
                format!("{:.1}° / {:.1}°", stats.mean_t_angle, stats.max_t_angle),
            ),
            Number::new(
                t!("lesson6-mod-run-26"),
                format!("{:.1}° / {:.1}°", stats.mean_tilt, stats.max_tilt),
            ),
            Number::new(
                t!("lesson6-mod-run-27"),
                format!("{:.1}° / {:.1}°", stats.mean_n_angle, stats.max_n_angle),
            ),
            Number::new(t!("lesson6-mod-run-28"), stats.near_pole),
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
