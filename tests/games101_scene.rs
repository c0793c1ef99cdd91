//! The one GAMES101 scene: `games101::COURSE` holds the course's camera, lights, material and
//! bump scales, and `tutor render`, lessons 4–7 and their pictures all read it.

use glam::{Vec2, Vec3};
use tutor::games101::{matrices, Frame, COURSE};
use tutor::lessons::lesson4_blinn_phong::Scene;
use tutor::shading::{blinn_phong, Light};
use tutor::stages::Reference;
use tutor::tangent::{course_tbn, height, height_differences, perturbed_normal};
use tutor::transform::{perspective, Frustum};
use tutor::{Mesh, Texture};

#[test]
fn the_course_scene_has_the_assignments_numbers() {
    assert_eq!(COURSE.eye, Vec3::new(0.0, 0.0, 10.0));
    assert_eq!((COURSE.fov_y, COURSE.near, COURSE.far), (45.0, 0.1, 50.0));
    assert_eq!(COURSE.lights[0], Light { position: Vec3::splat(20.0), intensity: Vec3::splat(500.0) });
    assert_eq!(COURSE.lights[1].position, Vec3::new(-20.0, 20.0, 0.0));
    assert_eq!(COURSE.ambient, Vec3::splat(10.0));
    let m = COURSE.material;
    assert_eq!((m.ka, m.ks, m.p), (Vec3::splat(0.005), Vec3::splat(0.7937), 150.0));
    // kd is the vertex colour (148, 121, 92) of the framework, on the 0–1 scale.
    assert_eq!((m.kd * 255.0).round(), Vec3::new(148.0, 121.0, 92.0));
    assert_eq!((COURSE.kh, COURSE.kn), (0.2, 0.1));
}

#[test]
fn the_frames_matrices_are_the_scenes_camera() {
    let frame = Frame { width: 400, height: 300, ..Frame::default() };
    let m = matrices(&frame);
    // The framework's view matrix is the translation by −eye: the camera's look_at, whose
    // rotation is the identity for an eye on +z looking at the origin.
    assert!(m.view_from_world.abs_diff_eq(COURSE.camera().view_from_world(), 1e-6));
    assert_eq!(m.view_from_world.w_axis.truncate(), -COURSE.eye);
    let expected = perspective(&Frustum::from_fov(45.0, 4.0 / 3.0, 0.1, 50.0));
    assert!(m.clip_from_view.abs_diff_eq(expected, 1e-6));
    // The eye's view-space position is the origin; the origin is 10 in front of it.
    assert!(m.view_from_world.transform_point3(COURSE.eye).length() < 1e-6);
    assert_eq!(m.view_from_world.transform_point3(Vec3::ZERO), Vec3::new(0.0, 0.0, -10.0));
}

#[test]
fn a_fit_goes_before_the_courses_model_matrix() {
    let fit = tutor::transform::scale(Vec3::splat(0.5));
    let plain = matrices(&Frame::default());
    let fitted = matrices(&Frame { fit: Some(fit), ..Frame::default() });
    assert_eq!(fitted.world_from_model, plain.world_from_model * fit);
    // The course's scale 2.5 after the fit's 0.5: a unit step along y becomes 1.25.
    assert!((fitted.world_from_model.transform_vector3(Vec3::Y).length() - 1.25).abs() < 1e-6);
}

#[test]
fn the_lessons_fit_only_a_model_that_is_not_near_the_unit_sphere() {
    let assets = tutor::lesson::assets_dir();
    let sphere = Mesh::load(&assets.join("sphere.obj")).unwrap();
    assert!(Frame::fitted(&sphere, (64, 64)).fit.is_none());
    let mut far = sphere.clone();
    far.positions.iter_mut().for_each(|p| *p = *p * 10.0 + Vec3::X * 30.0);
    let frame = Frame::fitted(&far, (64, 64));
    let scene = Scene::course(far, (64, 64));
    assert!(frame.fit.is_some() && scene.fitted);
    assert_eq!(scene.course, COURSE);
    // Fitted, the far model's centre lands where the sphere's does: the world origin.
    let (centre, _) = scene.mesh.bounds();
    assert!(scene.matrices.world_from_model.transform_point3(centre).length() < 1e-4);
}

#[test]
fn the_scenes_blinn_phong_is_the_shared_one_with_its_lights() {
    // At the origin facing the eye with kd = 0.5: light 1 at (20, 20, 20) gives
    // I/r² = 500/1200 and n·l = 1/√3, light 2 at (−20, 20, 0) n·l = 0; the ambient
    // 0.005·10 counts once per light; both highlights are below 1e-7 at p = 150.
    let n = Vec3::Z;
    let kd = Vec3::splat(0.5);
    let shaded = COURSE.blinn_phong(&Reference, Vec3::ZERO, n, kd);
    let expected = 2.0 * 0.05 + 0.5 * (500.0 / 1200.0) / 3f32.sqrt();
    assert!((shaded - Vec3::splat(expected)).abs().max_element() < 1e-6, "{shaded}");
    let m = tutor::shading::Material { kd, ..COURSE.material };
    let shared = blinn_phong(&Reference, Vec3::ZERO, n, COURSE.eye, &COURSE.lights, COURSE.ambient, &m);
    assert_eq!(shaded, shared);
}

#[test]
fn the_scenes_bump_is_the_courses_with_kh_and_kn() {
    // A ramp: the height grows by |(1, 1, 1)|/4·255 per texel to the right, 0 upward.
    let texels = (0..4 * 4).map(|i| Vec3::splat((i % 4) as f32 / 4.0).extend(1.0)).collect();
    let map = Texture { width: 4, height: 4, texels };
    let (n, uv) = (Vec3::new(0.0, 0.6, 0.8), Vec2::new(0.3, 0.6));
    let (bumped, h) = COURSE.bumped(&Reference, &map, n, uv);
    let (d_u, d_v) = height_differences(&map, uv, 0.2, 0.1);
    let step = 255.0 * 3f32.sqrt() / 4.0;
    assert!((d_u - 0.02 * step).abs() < 1e-4 && d_v == 0.0, "dU = {d_u}, dV = {d_v}");
    assert_eq!(bumped, perturbed_normal(course_tbn(n), d_u, d_v));
    assert_eq!(h, height(&map, uv));
    assert!((h - step).abs() < 1e-3, "uv (0.3, 0.6) reads texel column 1: h = {h}");
}

#[test]
fn a_render_with_a_shader_of_ones_own_runs_the_courses_frame() {
    let assets = tutor::lesson::assets_dir();
    let mesh = Mesh::load(&assets.join("sphere.obj")).unwrap();
    let frame = Frame { width: 96, height: 72, ..Frame::default() };
    let inputs = tutor::games101::Inputs { mesh: &mesh, texture: None, height_map: None };
    let normal = tutor::games101::render(tutor::games101::Shader::Normal, inputs, &frame).unwrap();
    // The normal shader written as one's own gives the same frame, pixel for pixel.
    let own = tutor::games101::render_shaded_with(&Reference, &mesh, &frame, |_, n| (n + Vec3::ONE) / 2.0);
    assert_eq!(own.framebuffer.color, normal.framebuffer.color);
    assert_eq!(own.stats, normal.stats);
    // Capturing the view depth: one value at each covered pixel, the nearer the larger −z.
    let (captured, depth) = tutor::games101::render_capture_with(&Reference, &mesh, &frame, |frag, n| {
        ((n + Vec3::ONE) / 2.0, Some(-frag.varyings.p_view.z))
    });
    assert_eq!(captured.framebuffer.color, normal.framebuffer.color);
    assert_eq!(depth.len(), normal.framebuffer.covered_count());
    // The unit sphere scaled by 2.5, its centre 10 in front of the eye: the visible half lies
    // at depths 7.5 (where it faces the eye) to under 10 (the silhouette).
    let (near, far) = depth.values().fold((f32::INFINITY, 0.0f32), |(a, b), &d| (a.min(d), b.max(d)));
    assert!((7.5..7.7).contains(&near) && far <= 10.0, "view depths {near} … {far}");
}
