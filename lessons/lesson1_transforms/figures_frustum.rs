//! Figure 2: the view frustum from the side (y–z) and from below (x–z): the eye, the near and
//! far planes at distances n and f, the field of view, t = n·tan(fov_y/2) and r = t·aspect on
//! the near plane, and one vertex of the model with its projection onto the near plane.

use crate::t;
use glam::{Vec2, Vec3};

use super::plot::{Plot, FRUSTUM};
use super::scene::{unique_edges, Scene, Stages};
use crate::figure::{panels, Panel};
use crate::lesson::{Figure, Number, Picture};
use crate::lessons::shown::Shown;
use crate::overlay::{Anchor, Style};

/// The near plane and the marks on it.
const NEAR: Style = Style::solid([120, 220, 255, 255], 3.0);
/// The far plane.
const FAR: Style = Style::solid([255, 150, 60, 255], 2.5);
/// The vertex and its ray through the eye.
const VERTEX: Style = Style::solid([255, 90, 200, 255], 1.5);
/// Dimension lines (n, f, t).
const DIMENSION: Style = Style::solid([235, 235, 235, 255], 1.2);

/// The numbers the figure draws, worked out once: a test recomputes them.
#[derive(Clone, Copy, Debug)]
pub struct FrustumSide {
    /// Near distance n.
    pub n: f32,
    /// Far distance f.
    pub f: f32,
    /// Vertical field of view in degrees.
    pub fov_y: f32,
    /// W / H.
    pub aspect: f32,
    /// (1.8) t = n·tan(fov_y/2): the near plane's top.
    pub t: f32,
    /// (1.8) r = t·aspect: the near plane's right edge.
    pub r: f32,
    /// The vertex drawn ([`top_vertex`]), followed through the chain.
    pub vertex: Stages,
    /// Its projection onto the near plane: (n·x/(−z), n·y/(−z), −n).
    pub on_near: Vec3,
}

impl FrustumSide {
    /// The numbers of `scene`'s frustum and of its top vertex.
    pub fn of(scene: &Scene) -> Option<FrustumSide> {
        let fr = scene.frustum();
        let vertex = top_vertex(scene)?;
        let p = vertex.p_view;
        // Similar triangles: the ray from the eye through p meets the plane z = −n where
        // x' / n = x / (−z) and y' / n = y / (−z); this is (1.4)'s x, y after the divide.
        let k = fr.near / -p.z;
        let on_near = Vec3::new(p.x * k, p.y * k, -fr.near);
        Some(FrustumSide {
            n: fr.near,
            f: fr.far,
            fov_y: scene.camera.fov_y,
            aspect: scene.aspect(),
            t: fr.t,
            r: fr.r,
            vertex,
            on_near,
        })
    }

    /// The vertex's NDC x, y read off the near plane: x'/r and y'/t.
    pub fn ndc_from_near(&self) -> Vec2 {
        Vec2::new(self.on_near.x / self.r, self.on_near.y / self.t)
    }
}

/// The figure's numbers as printed; each product is computed from the printed factors, so the
/// digits on the figure multiply out.
pub struct Printed {
    /// n, f.
    pub n: Shown,
    /// Far distance.
    pub f: Shown,
    /// t = n·tan(fov_y/2).
    pub t: Shown,
    /// W / H.
    pub aspect: Shown,
    /// r = t·aspect, from the printed t and aspect.
    pub r: Shown,
    /// The vertex's view-space x, y, and its depth d = −z.
    pub x: Shown,
    /// y.
    pub y: Shown,
    /// d = −z.
    pub d: Shown,
    /// x′ = n·x/d, y′ = n·y/d.
    pub x_near: Shown,
    /// y′.
    pub y_near: Shown,
    /// x′/r, y′/t: the vertex's NDC x and y.
    pub x_ndc: Shown,
    /// y′/t.
    pub y_ndc: Shown,
}

impl FrustumSide {
    /// The numbers as the figure prints them.
    pub fn printed(&self) -> Printed {
        let n = Shown::sig(self.n);
        let t = Shown::fixed(self.t, 5);
        let aspect = Shown::fixed(self.aspect, 4);
        let r = Shown::fixed(t.value * aspect.value, 5);
        let p = self.vertex.p_view;
        let (x, y, d) = (Shown::fixed(p.x, 4), Shown::fixed(p.y, 4), Shown::fixed(-p.z, 4));
        // (1.4), (1.7) x′ = n·x/(−z), y′ = n·y/(−z), from the printed digits.
        let x_near = Shown::fixed(n.value * x.value / d.value, 5);
        let y_near = Shown::fixed(n.value * y.value / d.value, 5);
        let x_ndc = Shown::fixed(x_near.value / r.value, 4);
        let y_ndc = Shown::fixed(y_near.value / t.value, 4);
        Printed { n, f: Shown::sig(self.f), t, aspect, r, x, y, d, x_near, y_near, x_ndc, y_ndc }
    }
}

/// The vertex the figure and the chain block follow: the one nearest the upper-right corner of
/// the picture (largest NDC x + y) among those inside the frustum, so that both its x and its
/// y are well away from the line of sight.
pub fn top_vertex(scene: &Scene) -> Option<Stages> {
    let inside = |s: &Stages| s.p_clip.w > 0.0 && s.p_ndc.abs().max_element() <= 1.0;
    let key = |s: &Stages| s.p_ndc.x + s.p_ndc.y;
    let all = scene.follow_all(&scene.matrices);
    let best = all.iter().filter(|s| inside(s)).copied().fold(None, |best: Option<Stages>, s| match best {
        Some(b) if key(&b) >= key(&s) => Some(b),
        _ => Some(s),
    });
    best.or_else(|| all.first().copied())
}

/// Which plane a panel shows: the depth −z to the right and y or x up.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Cut {
    /// y–z, seen from +x.
    Side,
    /// x–z, seen from below (−y), so that x points up like y in the side view.
    Below,
}

fn panel(scene: &Scene, s: &FrustumSide, cut: Cut) -> image::RgbaImage {
    let pr = s.printed();
    // The panel's vertical coordinate of a view-space point, and the near plane's half-size.
    let up = |p: Vec3| match cut {
        Cut::Side => p.y,
        Cut::Below => p.x,
    };
    let at = |p: Vec3| Vec2::new(-p.z, up(p));
    let half = match cut {
        Cut::Side => s.t,
        Cut::Below => s.r,
    };
    let far_half = half * s.f / s.n;
    let views: Vec<Vec3> = scene.follow_all(&scene.matrices).iter().map(|v| v.p_view).collect();
    let extent = views.iter().map(|&p| up(p).abs()).fold(far_half, f32::max) * 1.08;
    let depth = views.iter().map(|p| -p.z).fold(s.f, f32::max) * 1.04;
    let (lo, hi) = (Vec2::new(-0.45, -extent), Vec2::new(depth, extent));
    // The bottom margin holds the worked numbers, so the marks in the picture carry short names.
    let mut plot = Plot::with_margins(520, 560, lo, hi, [30.0, 30.0, 150.0, 50.0]);

    // The model, faintly, seen along the cut's third axis.
    let wire = Style::solid([200, 200, 210, 45], 0.6);
    for [a, b] in unique_edges(&scene.mesh) {
        plot.wire(at(views[a as usize]), at(views[b as usize]), wire);
    }
    // The frustum: two rays from the eye through the near plane's edges to the far plane.
    let eye = Vec2::ZERO;
    for sign in [1.0, -1.0] {
        plot.segment(eye, Vec2::new(s.f, sign * far_half), FRUSTUM.with_width(1.5));
    }
    plot.segment(Vec2::new(s.f, -far_half), Vec2::new(s.f, far_half), FAR);
    plot.segment(Vec2::new(s.n, -half), Vec2::new(s.n, half), NEAR);
    // The axes: depth in front of the camera to the right, y (or x) up.
    let (axis_right, axis_up, name_up) = match cut {
        Cut::Side => (Style::AXIS_Z, Style::AXIS_Y, "y_view"),
        Cut::Below => (Style::AXIS_Z, Style::AXIS_X, "x_view"),
    };
    plot.arrow(eye, Vec2::new(depth, 0.0), axis_right.with_width(1.5));
    plot.arrow(eye, Vec2::new(0.0, extent * 0.92), axis_up.with_width(1.5));
    plot.colored(Vec2::new(0.0, extent * 0.92), (6.0, -4.0), &format!("{name_up} ↑"), axis_up.rgba);

    // The field of view: an arc between the two rays, at the eye.
    let half_angle = (half / s.n).atan();
    let arc_r = s.n * 0.45;
    let arc: Vec<Vec2> = (0..=24)
        .map(|k| -half_angle + 2.0 * half_angle * k as f32 / 24.0)
        .map(|a| Vec2::new(a.cos(), a.sin()) * arc_r)
        .collect();
    plot.polyline(&arc, FRUSTUM.with_width(1.5));
    let fov_text = match cut {
        Cut::Side => format!("fov_y = {}°", s.fov_y),
        Cut::Below => format!("fov_x = 2·atan(r/n) = {:.1}°", 2.0 * half_angle.to_degrees()),
    };
    // Inside the wedge, below the line of sight, where the vertex's marks are not.
    let at_arc = Vec2::new((half_angle * 0.5).cos(), -(half_angle * 0.5).sin()) * arc_r;
    plot.colored(at_arc, (4.0, 4.0), &fov_text, FRUSTUM.rgba);

    // n and f as distances along the axis, drawn below it.
    let below = -extent * 0.86;
    for (d, text) in [(s.n, format!("n = {}", s.n)), (s.f, format!("f = {}", s.f))] {
        plot.segment(Vec2::new(0.0, below), Vec2::new(d, below), DIMENSION);
        plot.segment(Vec2::new(d, below - extent * 0.03), Vec2::new(d, below + extent * 0.03), DIMENSION);
        plot.colored(Vec2::new(d, below), (-60.0, -22.0), &text, DIMENSION.rgba);
    }
    plot.segment(Vec2::new(0.0, below - extent * 0.03), Vec2::new(0.0, below + extent * 0.03), DIMENSION);
    // The depth axis is named under the n and f dimension lines, which measure along it.
    plot.colored(Vec2::new(0.0, below), (0.0, 10.0), &t!("lesson1-frustum-panel-4"), axis_right.rgba);

    // t (or r) on the near plane: the half-height from the axis to the top edge, named above
    // the ray, between the eye and the near plane.
    let (c, name, v, on, ndc, half_shown) = match cut {
        Cut::Side => ("y", "t", &pr.y, &pr.y_near, &pr.y_ndc, &pr.t),
        Cut::Below => ("x", "r", &pr.x, &pr.x_near, &pr.x_ndc, &pr.r),
    };
    plot.point(Vec2::new(s.n, half), 4.0, NEAR);
    plot.label(Vec2::new(s.n, half), &format!("{name} = {half_shown}"), Anchor::AboveLeft);
    plot.colored(Vec2::new(s.n, -half), (6.0, 4.0), &t!("lesson1-frustum-panel-6", n = s.n), NEAR.rgba);
    plot.colored(
        Vec2::new(s.f, far_half),
        (-150.0, -22.0),
        &t!("lesson1-frustum-panel-7", f = s.f),
        FAR.rgba,
    );

    // The vertex, the ray from the eye through it, and where that ray meets the near plane.
    let p = at(s.vertex.p_view);
    let q = at(s.on_near);
    plot.segment(eye, p, VERTEX.with_width(1.0));
    plot.point(p, 4.5, VERTEX);
    plot.point(q, 4.5, VERTEX);
    plot.label(p, &t!("lesson1-label-vertex"), Anchor::AboveRight);
    plot.label(q, &format!("{c}′"), Anchor::AboveLeft);
    // The worked numbers, under the picture: each result from the printed factors.
    let lines = match cut {
        Cut::Side => [
            (format!("t = n·tan(fov_y/2) = {}·tan {}° = {}", pr.n, s.fov_y / 2.0, pr.t), NEAR.rgba),
            (t!("lesson1-frustum-panel-9", v = v, d = pr.d), VERTEX.rgba),
            (format!("y′ = n·y/(−z) = {}·{v}/{} = {on}", pr.n, pr.d), VERTEX.rgba),
            (format!("y′/t = {on}/{} = {ndc} = y_ndc (1.7)", pr.t), VERTEX.rgba),
        ],
        Cut::Below => [
            (format!("r = t·aspect = {}·{} = {}", pr.t, pr.aspect, pr.r), NEAR.rgba),
            (t!("lesson1-frustum-panel-13", v = v, d = pr.d), VERTEX.rgba),
            (format!("x′ = n·x/(−z) = {}·{v}/{} = {on}", pr.n, pr.d), VERTEX.rgba),
            (format!("x′/r = {on}/{} = {ndc} = x_ndc (1.7)", pr.r), VERTEX.rgba),
        ],
    };
    let height = plot.overlay().size().1 as f32;
    for (k, (line, rgba)) in lines.iter().enumerate() {
        plot.overlay().text_box(12.0, height - 132.0 + 28.0 * k as f32, line, *rgba);
    }
    plot.point(eye, 4.5, Style::MARK);
    plot.label(eye, &t!("lesson1-frustum-panel-16"), Anchor::AboveLeft);
    let title = match cut {
        Cut::Side => t!("lesson1-frustum-panel-17"),
        Cut::Below => t!("lesson1-frustum-panel-18"),
    };
    plot.overlay().legend(&[&title]);
    plot.into_image()
}

/// Figure 2: the frustum from the side and from below, with t, r and one projected vertex.
pub fn frustum_figure(scene: &Scene) -> Option<Figure> {
    let s = FrustumSide::of(scene)?;
    let picture = panels(
        &[
            Panel::new(panel(scene, &s, Cut::Side), t!("lesson1-frustum-frustum-figure-1")),
            Panel::new(panel(scene, &s, Cut::Below), t!("lesson1-frustum-frustum-figure-2")),
        ],
        2,
    );
    let pr = s.printed();
    let caption = t!(
        "lesson1-frustum-frustum-figure-3",
        fov = s.fov_y,
        n = pr.n,
        f = pr.f,
        half = s.fov_y / 2.0,
        t = pr.t,
        aspect = pr.aspect,
        r = pr.r,
        w = scene.width,
        h = scene.height,
        x = pr.x,
        y = pr.y,
        d = pr.d,
        yn = pr.y_near,
        xn = pr.x_near,
        ny = pr.y_ndc,
        nx = pr.x_ndc
    );
    let p = s.vertex.p_view;
    Some(Figure {
        file: "lesson1_frustum.png".into(),
        title: t!("lesson1-frustum-frustum-figure-4"),
        caption,
        tags: vec!["1.4", "1.7", "1.8"],
        numbers: vec![
            Number::new("t = n·tan(fov_y/2)", pr.t.text.clone()),
            Number::new("r = t·aspect", pr.r.text.clone()),
            Number::new(
                t!("lesson1-frustum-frustum-figure-7"),
                format!("({:.4}, {:.4}, {:.4})", p.x, p.y, p.z).replace('-', "−"),
            ),
            Number::new(t!("lesson1-frustum-frustum-figure-8"), format!("{}, {}", pr.x_near, pr.y_near)),
            Number::new("x′/r, y′/t", format!("{}, {}", pr.x_ndc, pr.y_ndc)),
            Number::new(
                t!("lesson1-frustum-frustum-figure-9"),
                format!("{:.4}, {:.4}", s.vertex.p_ndc.x, s.vertex.p_ndc.y).replace('-', "−"),
            ),
        ],
        picture: Picture::Png(picture),
    })
}
