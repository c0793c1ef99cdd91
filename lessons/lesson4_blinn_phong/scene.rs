//! The lesson's scene and its render: the course's lights and constants, the model under the
//! course's model matrix, and a G-buffer that keeps, per pixel, the surface the fragment shader
//! saw (the interpolated view-space position and the re-normalized normal), so every term can
//! be shown from one rasterization.

use crate::stages::Reference;
use glam::{Mat4, Vec2, Vec3};

use crate::framebuffer::Framebuffer;
use crate::games101::{self, Frame, COURSE};
use crate::mesh::Mesh;
use crate::pipeline::{triangles, vertex_stage, Matrices};
use crate::raster::{draw_capture, ClipVertex, DrawStats, PixelMap, RasterSettings};
use crate::shading::{blinn_phong_terms, Material, Terms};
use crate::transform::{look_at, orthographic, Frustum};
use crate::varyings::Interpolation;
use crate::viewport::screen_from_ndc;

/// What the fragment shader shades: the interpolated view-space position `p`, the
/// re-normalized normal `n`, and the interpolated normal before normalizing (for the figure of
/// what skipping that step does).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Interpolated view-space position.
    pub p: Vec3,
    /// Unit normal: the interpolated normal, re-normalized.
    pub n: Vec3,
    /// The interpolated normal as it comes out of interpolation (slightly shorter than 1).
    pub n_interpolated: Vec3,
}

/// Per pixel, the surface that won the depth test, and the frame the fragment shader wrote.
pub struct GBuffer {
    /// The winning surface of every drawn pixel (none where the normal was degenerate).
    pub surface: PixelMap<Surface>,
    /// The shaded frame (colour = what the shader returned).
    pub framebuffer: Framebuffer,
    /// Triangle and fragment counts.
    pub stats: DrawStats,
    /// Fragments whose interpolated normal was zero or not finite (left unshaded).
    pub bad_normals: usize,
}

impl GBuffer {
    /// Rasterizes `mesh` with the clip-space `vertices`, shading every fragment with `shade`.
    pub fn rasterize(
        mesh: &Mesh,
        vertices: &[ClipVertex],
        (width, height): (u32, u32),
        interpolation: Interpolation,
        shade: impl Fn(Surface) -> Vec3,
    ) -> GBuffer {
        let mut framebuffer = Framebuffer::new(width, height);
        let mut bad_normals = 0;
        let settings = RasterSettings { interpolation, ..Default::default() };
        let tris = triangles(mesh, vertices);
        let (stats, surface) = draw_capture(&Reference, &mut framebuffer, tris, &settings, |frag| {
            let n_interpolated = frag.varyings.normal;
            // Interpolated unit normals are shorter than 1 between vertices: re-normalize.
            let n = n_interpolated.normalize();
            if !n.is_finite() {
                bad_normals += 1;
                return (Vec3::ZERO, None);
            }
            let s = Surface { p: frag.varyings.p_view, n, n_interpolated };
            (shade(s), Some(s))
        });
        GBuffer { surface, framebuffer, stats, bad_normals }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.surface.width()
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.surface.height()
    }

    /// The surface at screen pixel (x, y), y counted from the bottom.
    pub fn at(&self, x: u32, y: u32) -> Option<Surface> {
        self.surface.at(x, y).copied()
    }

    /// Every drawn pixel with its surface: (x, y, surface).
    pub fn pixels(&self) -> impl Iterator<Item = (u32, u32, Surface)> + '_ {
        self.surface.iter().map(|(x, y, s)| (x, y, *s))
    }
}

/// Maps view-space points to screen pixels (y up) through a projection and the viewport.
#[derive(Clone, Copy, Debug)]
pub struct Projector {
    /// The projection (for the side view: the side camera's view matrix and an orthographic box).
    pub clip_from_view: Mat4,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Added to every screen position (for a padded image).
    pub offset: Vec2,
}

impl Projector {
    /// The same projector, its screen positions moved by `offset`.
    pub fn shifted(self, offset: Vec2) -> Projector {
        Projector { offset: self.offset + offset, ..self }
    }

    /// The screen position of view-space point `p_view`: project, divide by w, viewport.
    pub fn screen(&self, p_view: Vec3) -> Vec2 {
        let p_clip = self.clip_from_view * p_view.extend(1.0);
        screen_from_ndc(p_clip.truncate() / p_clip.w, self.width, self.height).truncate() + self.offset
    }
}

/// The scene of the lesson: the model, its frame and matrices, and the course's lights, eye and
/// material.
pub struct Scene {
    /// The model.
    pub mesh: Mesh,
    /// Size, angle, fit and interpolation, as `tutor render` takes them.
    pub frame: Frame,
    /// Model, view and projection.
    pub matrices: Matrices,
    /// Image size.
    pub size: (u32, u32),
    /// The course's camera, point lights (in view-space numbers, as the course gives them),
    /// the eye used for v (the course's (0, 0, 10) in view-space numbers), ambient intensity Ia
    /// and the material ka, kd, ks, p.
    pub course: games101::Scene,
    /// Whether the model was first fitted into the unit sphere (it did not already lie near it).
    pub fitted: bool,
    /// How attributes are interpolated (perspective-correct in this lesson).
    pub interpolation: Interpolation,
}

impl Scene {
    /// The course's scene for `mesh`, in the frame of [`Frame::fitted`].
    pub fn course(mesh: Mesh, size: (u32, u32)) -> Scene {
        let frame = Frame::fitted(&mesh, size);
        Scene {
            matrices: games101::matrices(&frame),
            mesh,
            frame,
            size,
            course: COURSE,
            fitted: frame.fit.is_some(),
            interpolation: frame.interpolation,
        }
    }

    /// The three terms at surface `s`, each summed over the lights (so the ambient is counted
    /// once per light, as the course does).
    pub fn terms(&self, s: Surface) -> Terms {
        self.terms_with(s, &self.course.material)
    }

    /// [`Scene::terms`] with another material (another exponent, say).
    pub fn terms_with(&self, s: Surface, m: &Material) -> Terms {
        let mut sum = Terms::default();
        let c = &self.course;
        for light in &c.lights {
            let t = blinn_phong_terms(&Reference, s.p, s.n, c.eye, light, c.ambient, m);
            sum.ambient += t.ambient;
            sum.diffuse += t.diffuse;
            sum.specular += t.specular;
        }
        sum
    }

    /// The terms of one light at surface `s`.
    pub fn light_terms(&self, s: Surface, light: usize) -> Terms {
        let c = &self.course;
        blinn_phong_terms(&Reference, s.p, s.n, c.eye, &c.lights[light], c.ambient, &c.material)
    }

    /// The shaded colour at `s`: Blinn-Phong summed over the lights (what the frame shows).
    pub fn shade(&self, s: Surface) -> Vec3 {
        self.course.blinn_phong(&Reference, s.p, s.n, self.course.material.kd)
    }

    /// The vertex stage of the model: clip-space positions and view-space varyings.
    pub fn vertices(&self) -> Vec<ClipVertex> {
        vertex_stage(&self.mesh, &self.matrices)
    }

    /// Renders the model through the camera, shaded with the course's Blinn-Phong.
    pub fn render(&self) -> GBuffer {
        GBuffer::rasterize(&self.mesh, &self.vertices(), self.size, self.interpolation, |s| self.shade(s))
    }

    /// The camera's projector (perspective).
    pub fn camera(&self) -> Projector {
        Projector {
            clip_from_view: self.matrices.clip_from_view,
            width: self.size.0,
            height: self.size.1,
            offset: Vec2::ZERO,
        }
    }

    /// The model's extent in view space: the centre of its box and the largest distance of a
    /// vertex from it.
    pub fn bounds_view(&self) -> (Vec3, f32) {
        let view_from_model = self.matrices.view_from_model();
        let p: Vec<Vec3> = self.mesh.positions.iter().map(|&q| view_from_model.transform_point3(q)).collect();
        let min = p.iter().fold(Vec3::splat(f32::INFINITY), |a, &q| a.min(q));
        let max = p.iter().fold(Vec3::splat(f32::NEG_INFINITY), |a, &q| a.max(q));
        let centre = (min + max) / 2.0;
        let radius = p.iter().map(|&q| q.distance(centre)).fold(0.0, f32::max);
        (centre, radius.max(1e-6))
    }

    /// A side view of the same scene, centred on `focus`: seen from view-space −x toward +x,
    /// orthographic, so view z runs to the right (toward the camera) and view y up, with true
    /// lengths in that plane.
    pub fn side_projector(&self, focus: Vec3) -> Projector {
        let (centre, r) = self.bounds_view();
        let target = Vec3::new(centre.x, focus.y, focus.z);
        let side_from_view = look_at(target - Vec3::X * 4.0 * r, target, Vec3::Y);
        let half = 1.3 * r;
        let aspect = self.size.0 as f32 / self.size.1 as f32;
        let box_ =
            Frustum { l: -half * aspect, r: half * aspect, b: -half, t: half, near: 0.5 * r, far: 8.0 * r };
        Projector {
            clip_from_view: orthographic(&box_) * side_from_view,
            width: self.size.0,
            height: self.size.1,
            offset: Vec2::ZERO,
        }
    }

    /// Renders the side view: the same vertices (same view-space p and n, so the same shading)
    /// placed on screen by the side projector.
    pub fn render_side(&self, side: &Projector) -> GBuffer {
        let mut vertices = self.vertices();
        for v in &mut vertices {
            v.p_clip = side.clip_from_view * v.varyings.p_view.extend(1.0);
        }
        GBuffer::rasterize(&self.mesh, &vertices, self.size, self.interpolation, |s| self.shade(s))
    }
}

/// How the probe was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProbeKind {
    /// On the flank of light 1's highlight, where (n·h)^p is between 0.15 and 0.45.
    Flank,
    /// The brightest specular pixel of light 1 (the model shows no clear highlight).
    Peak,
}

/// The probe: a pixel where all three terms can be seen.
#[derive(Clone, Copy, Debug)]
pub struct Probe {
    /// Pixel column.
    pub x: u32,
    /// Pixel row counted from the bottom (screen y).
    pub y: u32,
    /// What was shaded there.
    pub surface: Surface,
    /// How it was chosen.
    pub kind: ProbeKind,
}

impl Probe {
    /// The pixel centre on screen.
    pub fn centre(&self) -> Vec2 {
        Vec2::new(self.x as f32 + 0.5, self.y as f32 + 0.5)
    }
}

/// Chooses the probe among the pixels at least 3 pixels inside the silhouette: one where
/// light 1's specular factor max(0, n·h)^p lies in [0.15, 0.45] and n·l > 0.1, on the same row as
/// the highlight's peak if it can (so n and l do not line up on screen), to the left of it, as
/// near the peak as possible; failing that the peak itself; failing that any drawn pixel.
pub fn choose_probe(scene: &Scene, g: &GBuffer) -> Option<Probe> {
    let light = scene.course.lights.first()?;
    let factor = |s: &Surface| {
        let sv = crate::shading::shading_vectors(s.p, light.position, scene.course.eye);
        (s.n.dot(sv.l), s.n.dot(sv.h).max(0.0).powf(scene.course.material.p))
    };
    let drawn = |x: i64, y: i64| {
        x >= 0
            && y >= 0
            && x < g.width() as i64
            && y < g.height() as i64
            && g.at(x as u32, y as u32).is_some()
    };
    let inside = |x: u32, y: u32| {
        let (x, y) = (x as i64, y as i64);
        drawn(x - 3, y) && drawn(x + 3, y) && drawn(x, y - 3) && drawn(x, y + 3)
    };
    let interior: Vec<(u32, u32, Surface)> = g.pixels().filter(|&(x, y, _)| inside(x, y)).collect();
    let Some(&peak) = interior.iter().max_by(|a, b| factor(&a.2).1.total_cmp(&factor(&b.2).1)) else {
        let (x, y, surface) = g.pixels().next()?;
        return Some(Probe { x, y, surface, kind: ProbeKind::Peak });
    };
    let cost = |x: u32, y: u32| {
        let (dx, dy) = (x as f32 - peak.0 as f32, y as f32 - peak.1 as f32);
        // Rows away from the peak's cost much more than columns; the right side costs extra.
        dy.abs() * 10.0 + dx.abs() + if dx > 0.0 { 1000.0 } else { 0.0 }
    };
    let flank = interior
        .iter()
        .filter(|(_, _, s)| {
            let (n_dot_l, f) = factor(s);
            n_dot_l > 0.1 && (0.15..=0.45).contains(&f)
        })
        .min_by(|a, b| cost(a.0, a.1).total_cmp(&cost(b.0, b.1)));
    Some(match flank {
        Some(&(x, y, surface)) => Probe { x, y, surface, kind: ProbeKind::Flank },
        None => Probe { x: peak.0, y: peak.1, surface: peak.2, kind: ProbeKind::Peak },
    })
}
