//! Figures 1 and 2: the model's wireframe in world, view, NDC and screen space, and the
//! rasterized frame under the orthographic and the perspective projection.

use crate::t;
use glam::{Vec2, Vec3};

use super::plot::{observe, observed_bounds, thin_line, wire_style, Plot, FRAME, FRUSTUM, OBLIQUE};
use super::scene::{frustum_corners, unique_edges, v3, Projection, Scene, Stages, BOX_EDGES};
use crate::figure::{panels, Panel};
use crate::framebuffer::Framebuffer;
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Anchor, Overlay, Style};

/// Side of each panel of figure 1, in pixels.
const PANEL: u32 = 430;

/// Figure 1: four panels, one per space.
pub fn spaces_figure(scene: &Scene) -> Figure {
    let stages = scene.follow_all(&scene.matrices);
    let edges = unique_edges(&scene.mesh);
    let panels_ = [
        Panel::new(world_panel(scene, &stages, &edges), t!("lesson1-figures-spaces-figure-1")),
        Panel::new(view_panel(scene, &stages, &edges), t!("lesson1-figures-spaces-figure-2")),
        Panel::new(ndc_panel(&stages, &edges), t!("lesson1-figures-spaces-figure-3")),
        Panel::new(screen_panel(scene, &stages, &edges), t!("lesson1-figures-spaces-figure-4")),
    ];
    let (lo, hi) = super::scene::ranges(stages.iter().map(|s| s.p_ndc));
    Figure {
        file: "lesson1_spaces.png".into(),
        title: t!("lesson1-figures-spaces-figure-5"),
        caption: t!(
            "lesson1-figures-spaces-figure-6",
            eye = v3(scene.camera.eye, 1),
            n = scene.camera.near,
            f = scene.camera.far,
            w = scene.width,
            h = scene.height
        ),
        tags: vec!["1.1", "1.2", "1.3", "1.5", "1.6", "1.7"],
        numbers: vec![
            Number::new(t!("lesson1-figures-spaces-figure-7"), format!("[{:.3}, {:.3}]", lo.x, hi.x)),
            Number::new(t!("lesson1-figures-spaces-figure-8"), format!("[{:.3}, {:.3}]", lo.y, hi.y)),
            Number::new(t!("lesson1-figures-spaces-figure-9"), format!("[{:.3}, {:.3}]", lo.z, hi.z)),
            Number::new(t!("lesson1-figures-spaces-figure-10"), edges.len()),
        ],
        picture: Picture::Png(panels(&panels_, 2)),
    }
}

fn wireframe(plot: &mut Plot, points: &[Vec3], edges: &[[u32; 2]]) {
    let style = wire_style(edges.len());
    for &[a, b] in edges {
        let (a, b) = (points[a as usize], points[b as usize]);
        if a.is_finite() && b.is_finite() {
            plot.wire3(a, b, style);
        }
    }
}

/// The frustum's edges as `see` draws them: the near and far rectangles, and, with an apex,
/// the four lines from the eye through the near corners to the far ones.
fn frustum_lines(plot: &mut Plot, corners: &[Vec3; 8], apex: Option<Vec3>, see: impl Fn(Vec3) -> Vec2) {
    for [a, b] in BOX_EDGES {
        if apex.is_some() && a < 4 && b >= 4 {
            continue;
        }
        plot.segment(see(corners[a]), see(corners[b]), FRUSTUM);
    }
    if let Some(eye) = apex {
        for far in &corners[4..] {
            plot.segment(see(eye), see(*far), FRUSTUM.with_width(1.0));
        }
    }
}

/// The observer of the view and NDC panels: the depth in front of the camera to the right, y
/// up, and x toward the reader, drawn to the lower left at half length (a cabinet projection
/// seen from the camera's right). The camera looks to the right, so the near plane sits
/// between it and the far plane and never on top of it.
fn from_the_side(p: Vec3, depth: f32) -> Vec2 {
    Vec2::new(depth - OBLIQUE * p.x, p.y - OBLIQUE * p.x)
}

/// View space from the side: depth = −z_view.
fn view_side(p: Vec3) -> Vec2 {
    from_the_side(p, -p.z)
}

/// NDC from the side: depth = z_ndc, which grows away from the camera.
fn ndc_side(p: Vec3) -> Vec2 {
    from_the_side(p, p.z)
}

fn side_bounds(points: impl Iterator<Item = Vec2>) -> (Vec2, Vec2) {
    points.fold((Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY)), |(lo, hi), p| {
        (lo.min(p), hi.max(p))
    })
}

/// Three labelled axes from `origin` as `see` draws them (x red, y green, z blue).
fn axes_seen(plot: &mut Plot, see: &dyn Fn(Vec3) -> Vec2, origin: Vec3, length: [f32; 3], names: [&str; 3]) {
    let styles = [Style::AXIS_X, Style::AXIS_Y, Style::AXIS_Z];
    // Label offsets in canvas pixels (dy down): x's tip is lower left, y's up, z's to one side.
    let offsets = [(-18.0, 4.0), (6.0, -10.0), (-6.0, 6.0)];
    for k in 0..3 {
        let tip = origin + Vec3::AXES[k] * length[k];
        plot.arrow(see(origin), see(tip), styles[k]);
        plot.colored(see(tip), offsets[k], names[k], styles[k].rgba);
    }
}

fn world_panel(scene: &Scene, stages: &[Stages], edges: &[[u32; 2]]) -> image::RgbaImage {
    let world_from_view = scene.matrices.view_from_world.inverse();
    let corners = frustum_corners(&scene.frustum(), Projection::Perspective)
        .map(|p| world_from_view.transform_point3(p));
    let eye = scene.camera.eye;
    let points: Vec<Vec3> = stages.iter().map(|s| s.p_world).collect();
    let extra = [eye, Vec3::X * 1.6, Vec3::Y * 1.6, Vec3::Z * 1.6];
    let (lo, hi) = observed_bounds(points.iter().chain(&corners).chain(&extra).copied());
    let mut plot = Plot::new(PANEL, PANEL, lo, hi, 28.0);
    wireframe(&mut plot, &points, edges);
    frustum_lines(&mut plot, &corners, Some(eye), observe);
    plot.axes3(Vec3::ZERO, 1.6, ["x", "y", "z"]);
    // The camera's own axes (right, up, back): the rotation of (1.2) turns them onto x, y, z.
    let styles = [Style::AXIS_X, Style::AXIS_Y, Style::AXIS_Z];
    for (k, style) in styles.into_iter().enumerate() {
        let dir = world_from_view.transform_vector3(Vec3::AXES[k]) * 0.7;
        plot.arrow(observe(eye), observe(eye + dir), style.with_width(1.5));
    }
    plot.point(observe(eye), 4.0, Style::MARK);
    plot.colored(
        observe(eye),
        (-85.0, 44.0),
        &t!("lesson1-figures-world-panel-1", v1 = v3(eye, 1)),
        [255, 255, 255, 255],
    );
    plot.overlay().legend(&[&t!("lesson1-figures-world-panel-2"), &t!("lesson1-figures-world-panel-3")]);
    plot.into_image()
}

fn view_panel(scene: &Scene, stages: &[Stages], edges: &[[u32; 2]]) -> image::RgbaImage {
    let f = scene.frustum();
    let corners = frustum_corners(&f, Projection::Perspective);
    let points: Vec<Vec3> = stages.iter().map(|s| s.p_view).collect();
    let axis = [1.2, 0.9, 0.6];
    // The line of sight, −z, drawn past the far plane so that its label has room there.
    let sight = Vec3::new(0.0, 0.0, -1.3 * f.far);
    let extra = [Vec3::ZERO, Vec3::X * axis[0], Vec3::Y * axis[1], Vec3::Z * axis[2], sight];
    let (lo, hi) = side_bounds(points.iter().chain(&corners).chain(&extra).map(|&p| view_side(p)));
    let mut plot = Plot::with_margins(PANEL, PANEL, lo, hi, [28.0, 28.0, 28.0, 70.0]);
    for &[a, b] in edges {
        let (a, b) = (points[a as usize], points[b as usize]);
        if a.is_finite() && b.is_finite() {
            plot.wire(view_side(a), view_side(b), wire_style(edges.len()));
        }
    }
    frustum_lines(&mut plot, &corners, Some(Vec3::ZERO), view_side);
    axes_seen(&mut plot, &view_side, Vec3::ZERO, axis, ["x", "y", "z"]);
    plot.point(Vec2::ZERO, 4.5, Style::MARK);
    // Up and to the left of the camera: the quadrant no axis and no frustum edge crosses.
    plot.colored(Vec2::ZERO, (-136.0, -34.0), &t!("lesson1-figures-view-panel-1"), Style::MARK.rgba);
    plot.arrow(Vec2::ZERO, view_side(sight), FRUSTUM.with_width(1.0));
    plot.colored(view_side(sight), (-104.0, -26.0), &t!("lesson1-figures-view-panel-2"), FRUSTUM.rgba);
    plot.label(view_side(corners[1]), &t!("lesson1-figures-view-panel-3", near = f.near), Anchor::BelowRight);
    plot.label(view_side(corners[6]), &t!("lesson1-figures-view-panel-4", far = f.far), Anchor::AboveLeft);
    plot.overlay().legend(&[&t!("lesson1-figures-view-panel-5"), &t!("lesson1-figures-view-panel-6")]);
    plot.into_image()
}

fn ndc_panel(stages: &[Stages], edges: &[[u32; 2]]) -> image::RgbaImage {
    let cube = frustum_corners(
        &crate::transform::Frustum { l: -1.0, r: 1.0, b: -1.0, t: 1.0, near: 1.0, far: -1.0 },
        Projection::Orthographic,
    );
    let points: Vec<Vec3> = stages.iter().map(|s| s.p_ndc).collect();
    let axis = [1.4, 1.4, 1.4];
    let extra = [Vec3::X * axis[0], Vec3::Y * axis[1], Vec3::Z * axis[2]];
    let (lo, hi) = side_bounds(points.iter().chain(&cube).chain(&extra).map(|&p| ndc_side(p)));
    let mut plot = Plot::with_margins(PANEL, PANEL, lo, hi, [28.0, 28.0, 40.0, 70.0]);
    for &[a, b] in edges {
        let (a, b) = (points[a as usize], points[b as usize]);
        if a.is_finite() && b.is_finite() {
            plot.wire(ndc_side(a), ndc_side(b), wire_style(edges.len()));
        }
    }
    for [a, b] in BOX_EDGES {
        plot.segment(ndc_side(cube[a]), ndc_side(cube[b]), FRAME.with_width(1.0));
    }
    // The near face (z = −1), where the near plane went, in the frustum's colour.
    for k in 0..4 {
        plot.segment(ndc_side(cube[k]), ndc_side(cube[(k + 1) % 4]), FRUSTUM.with_width(2.0));
    }
    axes_seen(&mut plot, &ndc_side, Vec3::ZERO, axis, ["x", "y", "z"]);
    // The cube's corners: 0–3 the near face z = −1, 4–7 the far face z = +1.
    plot.label(ndc_side(cube[3]), &t!("lesson1-figures-ndc-panel-1"), Anchor::AboveLeft);
    plot.label(ndc_side(cube[7]), &t!("lesson1-figures-ndc-panel-2"), Anchor::AboveLeft);
    plot.label(ndc_side(cube[1]), "(1, −1, −1)", Anchor::BelowRight);
    plot.overlay().legend(&[&t!("lesson1-figures-ndc-panel-3"), &t!("lesson1-figures-ndc-panel-4")]);
    plot.into_image()
}

fn screen_panel(scene: &Scene, stages: &[Stages], edges: &[[u32; 2]]) -> image::RgbaImage {
    let (w, h) = (scene.width as f32, scene.height as f32);
    let mut plot =
        Plot::with_margins(PANEL, PANEL, Vec2::ZERO, Vec2::new(w, h) * 1.1, [40.0, 16.0, 36.0, 34.0]);
    let style = wire_style(edges.len());
    for &[a, b] in edges {
        let (a, b) = (stages[a as usize].p_screen, stages[b as usize].p_screen);
        plot.wire(a.truncate(), b.truncate(), style);
    }
    let rect = [Vec2::ZERO, Vec2::new(w, 0.0), Vec2::new(w, h), Vec2::new(0.0, h)];
    for k in 0..4 {
        plot.segment(rect[k], rect[(k + 1) % 4], FRAME.with_width(1.0));
    }
    plot.arrow(Vec2::ZERO, Vec2::new(w * 1.1, 0.0), Style::AXIS_X);
    plot.arrow(Vec2::ZERO, Vec2::new(0.0, h * 1.1), Style::AXIS_Y);
    plot.colored(
        Vec2::new(w * 1.1, 0.0),
        (-50.0, -26.0),
        &t!("lesson1-figures-screen-panel-1"),
        Style::AXIS_X.rgba,
    );
    plot.colored(
        Vec2::new(0.0, h * 1.1),
        (4.0, -4.0),
        &t!("lesson1-figures-screen-panel-2"),
        Style::AXIS_Y.rgba,
    );
    plot.colored(Vec2::ZERO, (-30.0, 4.0), "(0, 0)", [255, 255, 255, 255]);
    plot.colored(Vec2::new(w, 0.0), (-20.0, 4.0), &format!("W = {}", scene.width), [255, 255, 255, 255]);
    plot.colored(Vec2::new(0.0, h), (-38.0, -8.0), &format!("H = {}", scene.height), [255, 255, 255, 255]);
    plot.overlay().legend(&[&t!("lesson1-figures-screen-panel-3")]);
    plot.into_image()
}

/// The edges whose midpoint passes the frame's depth test (a hidden-line wireframe).
fn visible_edges(fb: &Framebuffer, stages: &[Stages], edges: &[[u32; 2]]) -> Vec<(Vec2, Vec2)> {
    let (lo, hi) = fb
        .depth
        .iter()
        .filter(|d| d.is_finite())
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &d| (l.min(d), h.max(d)));
    let eps = ((hi - lo) * 0.02).max(1e-4);
    edges
        .iter()
        .filter_map(|&[a, b]| {
            let (a, b) = (stages[a as usize].p_screen, stages[b as usize].p_screen);
            let m = (a + b) / 2.0;
            let (x, y) = (m.x.floor(), m.y.floor());
            if !(m.is_finite() && x >= 0.0 && y >= 0.0 && x < fb.width as f32 && y < fb.height as f32) {
                return None;
            }
            let depth = fb.depth[fb.index(x as u32, y as u32)];
            (m.z <= depth + eps).then_some((a.truncate(), b.truncate()))
        })
        .collect()
}

/// The model-space bounding box's 8 corners (in [`frustum_corners`]' order).
pub fn model_box(scene: &Scene) -> [Vec3; 8] {
    let (lo, hi) = super::scene::ranges(scene.mesh.positions.iter().copied());
    let f = crate::transform::Frustum { l: lo.x, r: hi.x, b: lo.y, t: hi.y, near: -hi.z, far: -lo.z };
    frustum_corners(&f, Projection::Orthographic)
}

/// One frame with its hidden-line wireframe and the model's bounding box drawn over it.
fn annotated_render(scene: &Scene, projection: Projection, fb: &Framebuffer, name: &str) -> image::RgbaImage {
    let m = scene.matrices_for(projection);
    let stages = scene.follow_all(&m);
    let edges = unique_edges(&scene.mesh);
    let mut img = fb.to_image();
    let style = wire_style(edges.len() / 2);
    let h = fb.height as f32;
    for (a, b) in visible_edges(fb, &stages, &edges) {
        thin_line(&mut img, Vec2::new(a.x, h - a.y), Vec2::new(b.x, h - b.y), style.rgba);
    }
    let mut overlay = Overlay::from_image(&img, 1);
    let box_stages = model_box(scene).map(|p| scene.follow(p, &m));
    let corners = box_stages.map(|s| s.p_screen.truncate());
    for [a, b] in BOX_EDGES {
        overlay.segment(corners[a], corners[b], Style::EDGE.with_width(1.5));
    }
    // The box's vertical edges nearest to and farthest from the camera, with their lengths.
    let vertical = [[0, 3], [1, 2], [4, 7], [5, 6]];
    let depth = |[a, b]: [usize; 2]| box_stages[a].p_view.z + box_stages[b].p_view.z;
    let near = vertical.iter().copied().fold(vertical[0], |x, e| if depth(e) > depth(x) { e } else { x });
    let far = vertical.iter().copied().fold(vertical[0], |x, e| if depth(e) < depth(x) { e } else { x });
    for (e, what) in
        [(near, t!("lesson1-figures-annotated-render-1")), (far, t!("lesson1-figures-annotated-render-2"))]
    {
        let (a, b) = (corners[e[0]], corners[e[1]]);
        overlay.segment(a, b, Style::MARK.with_width(2.5));
        // The edge's depth in front of the camera at its midpoint, w = −z_view.
        let d = -(box_stages[e[0]].p_view.z + box_stages[e[1]].p_view.z) / 2.0;
        overlay.label(
            (a + b) / 2.0,
            &t!(
                "lesson1-figures-annotated-render-3",
                what = what,
                v2 = format!("{:.0}", (a - b).length()),
                d = format!("{:.2}", d)
            ),
            Anchor::AboveRight,
        );
    }
    overlay.legend(&[
        name,
        &t!("lesson1-figures-annotated-render-4"),
        &t!("lesson1-figures-annotated-render-5"),
        &t!("lesson1-figures-annotated-render-6"),
    ]);
    overlay.into_image()
}

/// Pixels per world unit of a short vertical segment at `p_view`, under `projection`.
pub fn pixels_per_unit(scene: &Scene, projection: Projection, p_view: Vec3) -> f32 {
    let m = scene.matrices_for(projection);
    let screen = |p: Vec3| {
        let p_clip = m.clip_from_view * p.extend(1.0);
        scene.screen_from_ndc().transform_point3(p_clip.truncate() / p_clip.w)
    };
    let d = 0.01;
    (screen(p_view + Vec3::Y * d) - screen(p_view)).length() / d
}

/// Figure 2: the same camera through both projections.
pub fn projections_figure(scene: &Scene, persp: &Framebuffer, ortho: &Framebuffer) -> Figure {
    let ortho_box = scene.ortho_box();
    let views: Vec<Vec3> = scene.follow_all(&scene.matrices).iter().map(|s| s.p_view).collect();
    let nearest =
        views.iter().copied().fold(Vec3::splat(f32::NEG_INFINITY), |a, p| if p.z > a.z { p } else { a });
    let farthest =
        views.iter().copied().fold(Vec3::splat(f32::INFINITY), |a, p| if p.z < a.z { p } else { a });
    let ppu = |proj, p| pixels_per_unit(scene, proj, p);
    let (pn, pf) = (ppu(Projection::Perspective, nearest), ppu(Projection::Perspective, farthest));
    let (on, of) = (ppu(Projection::Orthographic, nearest), ppu(Projection::Orthographic, farthest));
    let picture = panels(
        &[
            Panel::new(
                annotated_render(
                    scene,
                    Projection::Orthographic,
                    ortho,
                    &t!("lesson1-figures-projections-figure-1"),
                ),
                t!("lesson1-figures-projections-figure-2"),
            ),
            Panel::new(
                annotated_render(
                    scene,
                    Projection::Perspective,
                    persp,
                    &t!("lesson1-figures-projections-figure-3"),
                ),
                t!("lesson1-figures-projections-figure-4"),
            ),
        ],
        2,
    );
    Figure {
        file: "lesson1_ortho_vs_persp.png".into(),
        title: t!("lesson1-figures-projections-figure-5"),
        caption: t!(
            "lesson1-figures-projections-figure-6",
            l = format!("{:.2}", ortho_box.l),
            r = format!("{:.2}", ortho_box.r),
            b = format!("{:.2}", ortho_box.b),
            t = format!("{:.2}", ortho_box.t)
        ),
        tags: vec!["1.3", "1.4", "1.5"],
        numbers: vec![
            Number::new(
                t!("lesson1-figures-projections-figure-7", v1 = format!("{:.2}", -nearest.z)),
                format!("{pn:.1}"),
            ),
            Number::new(
                t!("lesson1-figures-projections-figure-8", v1 = format!("{:.2}", -farthest.z)),
                format!("{pf:.1}"),
            ),
            Number::new(
                t!("lesson1-figures-projections-figure-9"),
                t!(
                    "lesson1-figures-projections-figure-10",
                    v1 = format!("{:.3}", pn / pf),
                    v2 = format!("{:.3}", farthest.z / nearest.z)
                ),
            ),
            Number::new(t!("lesson1-figures-projections-figure-11"), format!("{on:.1} / {of:.1}")),
        ],
        picture: Picture::Png(picture),
    }
}
