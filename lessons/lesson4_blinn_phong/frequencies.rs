//! Shading frequencies: where Blinn-Phong is evaluated. Flat shading evaluates it once per
//! triangle, Gouraud shading once per vertex and interpolates the colours, Phong shading
//! interpolates the normal and evaluates it at every pixel (what the rest of this lesson does).
//! All three run through the shared rasterizer; only what the vertices carry and what the
//! fragment shader does differ.

use crate::t;
use glam::{Vec2, Vec3};

use super::scene::{Scene, Surface};
use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::triangles;
use crate::raster::{draw_capture, ClipVertex, PixelMap, RasterSettings};
use crate::shading::Terms;
use crate::stages::Reference;

/// Where the lighting is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frequency {
    /// (4.5) Once per triangle: at its centroid with its face normal; every pixel of the
    /// triangle gets that colour.
    Flat,
    /// (4.6) Once per vertex, with the vertex normal; the rasterizer interpolates the colours.
    Gouraud,
    /// (4.7) Once per pixel, with the interpolated and re-normalized normal.
    Phong,
}

impl Frequency {
    /// All three, coarsest first.
    pub const ALL: [Frequency; 3] = [Frequency::Flat, Frequency::Gouraud, Frequency::Phong];

    /// Its name.
    pub fn name(self) -> String {
        t!(match self {
            Frequency::Flat => "lesson4-frequency-Flat-name",
            Frequency::Gouraud => "lesson4-frequency-Gouraud-name",
            Frequency::Phong => "lesson4-frequency-Phong-name",
        })
    }
}

/// A coarse UV sphere of radius 1: `segments` around the y axis, `rings` from pole to pole,
/// each vertex's normal its own position (the true sphere's normal there).
pub fn coarse_sphere(segments: u32, rings: u32) -> Mesh {
    let mut positions = Vec::new();
    for j in 0..=rings {
        let theta = std::f32::consts::PI * j as f32 / rings as f32;
        for i in 0..=segments {
            let phi = std::f32::consts::TAU * i as f32 / segments as f32;
            positions.push(Vec3::new(theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin()));
        }
    }
    let at = |i: u32, j: u32| j * (segments + 1) + i;
    let mut tris = Vec::new();
    for j in 0..rings {
        for i in 0..segments {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            // Counter-clockwise seen from outside; the caps' degenerate halves are left out.
            if j > 0 {
                tris.push([a, d, b]);
            }
            if j + 1 < rings {
                tris.push([b, d, c]);
            }
        }
    }
    Mesh {
        path: t!("lesson4-frequencies-coarse-sphere-1", segments = segments, rings = rings).into(),
        normals: positions.clone(),
        positions,
        uvs: None,
        triangles: tris,
        normals_computed: false,
    }
}

/// One triangle's flat-shading inputs: its centroid and unit face normal in view space.
fn face(v: &[ClipVertex; 3]) -> Surface {
    let p = v.map(|v| v.varyings.p_view);
    let centroid = (p[0] + p[1] + p[2]) / 3.0;
    let mut n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
    // Outward, the side the vertex normals point to, whatever the winding.
    if n.dot(v[0].varyings.normal + v[1].varyings.normal + v[2].varyings.normal) < 0.0 {
        n = -n;
    }
    Surface { p: centroid, n, n_interpolated: n }
}

/// The scene's model drawn with `frequency`, keeping at every pixel `value` of the terms (the
/// sum, or one term) as that frequency computes it, unquantized; and the frame of the sums.
pub fn render(
    scene: &Scene,
    frequency: Frequency,
    value: impl Fn(&Terms) -> Vec3,
) -> (PixelMap<Vec3>, Framebuffer) {
    let mut vertices = scene.vertices();
    let mut fb = Framebuffer::new(scene.size.0, scene.size.1);
    let settings = RasterSettings { interpolation: scene.interpolation, ..Default::default() };
    let (_, kept) = match frequency {
        Frequency::Phong => {
            draw_capture(&Reference, &mut fb, triangles(&scene.mesh, &vertices), &settings, |frag| {
                // (4.7) The normal interpolated, re-normalized, and the terms at every pixel.
                let n = frag.varyings.normal.normalize();
                let s = Surface { p: frag.varyings.p_view, n, n_interpolated: frag.varyings.normal };
                let v = value(&scene.terms(s));
                (v, Some(v))
            })
        }
        Frequency::Gouraud => {
            for v in &mut vertices {
                // (4.6) The terms at each vertex, with its normal; carried as its colour.
                let n = v.varyings.normal.normalize();
                let s = Surface { p: v.varyings.p_view, n, n_interpolated: n };
                v.varyings.color = value(&scene.terms(s));
            }
            let tris = triangles(&scene.mesh, &vertices);
            draw_capture(&Reference, &mut fb, tris, &settings, |frag| {
                // The colours interpolated across the triangle, nothing evaluated here.
                let c = frag.varyings.color;
                (c, Some(c))
            })
        }
        Frequency::Flat => {
            let tris = triangles(&scene.mesh, &vertices).map(|mut t| {
                // (4.5) The terms once per triangle: at its centroid, with its face normal.
                let c = value(&scene.terms(face(&t)));
                for v in &mut t {
                    v.varyings.color = c;
                }
                t
            });
            draw_capture(&Reference, &mut fb, tris, &settings, |frag| {
                let c = frag.varyings.color;
                (c, Some(c))
            })
        }
    };
    (kept, fb)
}

/// The largest red value in a map, and the pixel that holds it.
pub fn peak(map: &PixelMap<Vec3>) -> (f32, (u32, u32)) {
    map.iter().fold((0.0, (0, 0)), |best, (x, y, v)| if v.x > best.0 { (v.x, (x, y)) } else { best })
}

/// The screen position of every vertex of the scene's model that faces the camera (n·(−p) > 0),
/// with the specular term there: the only points at which Gouraud shading evaluates it.
pub fn front_vertices(scene: &Scene) -> Vec<(Vec2, f32)> {
    let camera = scene.camera();
    scene
        .vertices()
        .iter()
        .filter(|v| v.varyings.normal.dot(-v.varyings.p_view) > 0.0)
        .map(|v| {
            let n = v.varyings.normal.normalize();
            let s = Surface { p: v.varyings.p_view, n, n_interpolated: n };
            (camera.screen(v.varyings.p_view), scene.terms(s).specular.x)
        })
        .collect()
}

/// The coarse sphere of the figure and the checkpoint: 16 segments, 8 rings (22.5° apart).
pub const SEGMENTS: u32 = 16;
/// Its rings.
pub const RINGS: u32 = 8;

/// The peak of the specular term (red, both lights) under each frequency on the coarse sphere
/// at `size`, in the order of [`Frequency::ALL`], with where each is.
pub fn specular_peaks(size: (u32, u32)) -> [(f32, (u32, u32)); 3] {
    let scene = Scene::course(coarse_sphere(SEGMENTS, RINGS), size);
    Frequency::ALL.map(|f| peak(&render(&scene, f, |t| t.specular).0))
}

/// Figure: flat, Gouraud and Phong shading side by side on the coarse sphere, the sum and the
/// specular term alone, with the vertices Gouraud shades at and Phong's highlight peak.
pub fn frequencies_figure(size: (u32, u32)) -> crate::lesson::Figure {
    use crate::figure::{format_number, panels, Panel};
    use crate::lesson::{Figure, Number};
    use crate::overlay::{Overlay, Style};

    let scene = Scene::course(coarse_sphere(SEGMENTS, RINGS), size);
    let bg = Vec3::from(crate::figure::BACKGROUND.map(|c| c as f32 / 255.0));
    let sums = Frequency::ALL.map(|f| render(&scene, f, |t| t.sum()).0);
    let speculars = Frequency::ALL.map(|f| render(&scene, f, |t| t.specular).0);
    let peaks = speculars.each_ref().map(peak);
    let (phong_peak, phong_at) = peaks[2];
    // One scale for the bottom row: 1 over Phong's printed peak, the largest of the three.
    let scale = crate::lessons::shown::Scale::of(phong_peak);
    let k = scale.factor();
    let ring_at = Vec2::new(phong_at.0 as f32 + 0.5, phong_at.1 as f32 + 0.5);
    let vertices = front_vertices(&scene);
    let nearest = vertices.iter().map(|(p, _)| p.distance(ring_at)).fold(f32::INFINITY, f32::min);
    let best_vertex = vertices.iter().map(|v| v.1).fold(0.0, f32::max);
    let ring = Style::solid([80, 230, 255, 255], 2.0);
    let mut list = Vec::new();
    for (k_f, f) in Frequency::ALL.iter().enumerate() {
        let mut o = Overlay::from_image(&sums[k_f].to_image(bg, |v| *v), 1);
        o.ring(ring_at, 14.0, ring);
        if k_f == 0 {
            o.legend(&[&t!("lesson4-frequencies-frequencies-figure-1")]);
        }
        let tag = ["(4.5)", "(4.6)", "(4.7)"][k_f];
        list.push(Panel::new(
            o.into_image(),
            t!("lesson4-frequencies-frequencies-figure-2", tag = tag, v2 = f.name()),
        ));
    }
    for (k_f, f) in Frequency::ALL.iter().enumerate() {
        let mut o = Overlay::from_image(&speculars[k_f].to_image(bg, |v| *v * k), 1);
        o.ring(ring_at, 14.0, ring);
        if *f == Frequency::Gouraud {
            for (p, _) in &vertices {
                o.point(*p, 2.5, Style::solid([255, 210, 60, 255], 1.0));
            }
            o.legend(&[
                &t!("lesson4-frequencies-frequencies-figure-3"),
                &t!("lesson4-frequencies-frequencies-figure-4"),
            ]);
        }
        if k_f == 0 {
            let one = t!("lesson4-frequencies-frequencies-figure-5", v1 = scale.text());
            o.legend(&[&one]);
        }
        let peak = crate::lessons::shown::Shown::sig(peaks[k_f].0);
        let caption = t!("lesson4-frequencies-frequencies-figure-6", v1 = f.name(), peak = peak, k = scale.k);
        list.push(Panel::new(o.into_image(), caption));
    }
    let numbers = vec![
        Number::new(
            t!("lesson4-label-model"),
            t!("lesson4-frequencies-frequencies-figure-7", v1 = scene.mesh.triangles.len()),
        ),
        Number::new(t!("lesson4-frequencies-frequencies-figure-8"), {
            let p = peaks.map(|p| format_number(p.0));
            format!("{}, {}, {}", p[0], p[1], p[2])
        }),
        Number::new(t!("lesson4-frequencies-frequencies-figure-9"), format_number(best_vertex)),
        Number::new(
            t!("lesson4-frequencies-frequencies-figure-10"),
            t!("lesson4-frequencies-frequencies-figure-11", nearest = format!("{:.1}", nearest)),
        ),
    ];
    let caption = t!(
        "lesson4-frequencies-frequencies-figure-12",
        v1 = scene.mesh.triangles.len(),
        v2 = SEGMENTS,
        v3 = RINGS,
        v4 = scale.text(),
        nearest = format!("{:.0}", nearest),
        v6 = format_number(peaks[1].0),
        v7 = format_number(best_vertex),
        v8 = format_number(phong_peak),
        v9 = format_number(peaks[0].0)
    );
    Figure::png(
        "lesson4_frequencies.png",
        t!("lesson4-frequencies-frequencies-figure-13"),
        caption,
        &["4.5", "4.6", "4.7"],
        numbers,
        panels(&list, 3),
    )
}

/// Checkpoint: on the coarse sphere at 128×128, Phong shading reaches the specular peak
/// ks·I/r² of light 1 between the vertices; Gouraud shading never exceeds the brightest
/// vertex, a fraction of it; flat shading holds one value per facet.
pub fn gouraud_loses_the_highlight_between_the_vertices() -> crate::lesson::Outcome {
    use crate::lesson::Outcome;
    let size = (128, 128);
    let scene = Scene::course(coarse_sphere(SEGMENTS, RINGS), size);
    let [flat, gouraud, phong] = Frequency::ALL.map(|f| render(&scene, f, |t| t.specular).0);
    let (phong_peak, at) = peak(&phong);
    // At Phong's peak pixel n ≈ h for the nearer light, light 2 at (−20, 20, 0), so Ls ≈ ks·I/r²
    // of that light there (the other adds ~0 at p = 150).
    let p = phong.at(at.0, at.1).map_or(Vec3::ZERO, |_| {
        let mut fb = Framebuffer::new(size.0, size.1);
        let tris = triangles(&scene.mesh, &scene.vertices()).collect::<Vec<_>>();
        let settings = RasterSettings { interpolation: scene.interpolation, ..Default::default() };
        let (_, p) =
            draw_capture(&Reference, &mut fb, tris, &settings, |f| (Vec3::ZERO, Some(f.varyings.p_view)));
        p.at(at.0, at.1).copied().unwrap_or(Vec3::ZERO)
    });
    let ks = scene.course.material.ks.x;
    let full = scene
        .course
        .lights
        .iter()
        .map(|l| ks * l.intensity.x / (l.position - p).length_squared())
        .fold(0.0, f32::max);
    let best_vertex = front_vertices(&scene).iter().map(|v| v.1).fold(0.0, f32::max);
    let (gouraud_peak, _) = peak(&gouraud);
    let (flat_peak, _) = peak(&flat);
    let facet_values = {
        let mut v: Vec<u32> = flat.values().map(|c| c.x.to_bits()).collect();
        v.sort_unstable();
        v.dedup();
        v.len()
    };
    Outcome::all([
        Outcome::close(
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-1"),
            phong_peak as f64,
            full as f64,
            0.05 * full as f64,
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-2"),
        ),
        Outcome::check(
            gouraud_peak <= best_vertex + 1e-6 && gouraud_peak >= 0.9 * best_vertex,
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-3"),
            t!(
                "lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-4",
                best_vertex = format!("{:.4}", best_vertex)
            ),
            format!("{gouraud_peak:.4}"),
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-5"),
        ),
        Outcome::check(
            gouraud_peak < 0.25 * phong_peak,
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-6"),
            t!(
                "lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-7",
                phong_peak = format!("{:.4}", phong_peak)
            ),
            format!("{gouraud_peak:.4}"),
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-8"),
        ),
        Outcome::check(
            facet_values <= scene.mesh.triangles.len() && flat_peak <= phong_peak,
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-9"),
            t!(
                "lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-10",
                v1 = scene.mesh.triangles.len()
            ),
            t!(
                "lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-11",
                facet_values = facet_values,
                flat_peak = format!("{:.4}", flat_peak)
            ),
            t!("lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-12"),
        ),
    ])
}
