//! `tutor trace`: one pixel's story. Its colour is the rendered pixel on random pixels of every
//! shader, angle and interpolation; an uncovered pixel says so and why; its numbers are the
//! hand-worked ones; two traces name the first stage that differs; the command works end to
//! end and answers bad input with one line.

mod common;

use std::path::{Path, PathBuf};

use glam::{Mat4, Vec2, Vec3};
use tutor::games101::{render_with, Frame, Inputs, Shader};
use tutor::stages::{ReadableReference, Stage, StageSet};
use tutor::trace::{first_difference, json, text, trace, Trace, Value};
use tutor::{Interpolation, Mesh, Reference, Stages, Texture};

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// The tutor's own scene: what `tutor render` draws without `--data`.
struct Assets {
    mesh: Mesh,
    texture: Texture,
    height_map: Texture,
}

impl Assets {
    fn load(model: &Path, texture: &Path, height_map: &Path) -> Assets {
        Assets {
            mesh: Mesh::load(model).unwrap(),
            texture: Texture::load(texture).unwrap(),
            height_map: Texture::load(height_map).unwrap(),
        }
    }

    fn own() -> Assets {
        let a = assets();
        Assets::load(&a.join("sphere.obj"), &a.join("bricks.png"), &a.join("bricks_height.png"))
    }

    fn inputs(&self) -> Inputs<'_> {
        Inputs { mesh: &self.mesh, texture: Some(&self.texture), height_map: Some(&self.height_map) }
    }
}

/// A small deterministic generator, so the pixels are random but the same on every run.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: u32) -> u32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n as u64) as u32
    }
}

fn frame(width: u32, height: u32, angle: f32, interpolation: Interpolation) -> Frame {
    Frame { width, height, angle, interpolation, ..Frame::default() }
}

/// Traces `count` random covered pixels of each shader, interpolation and angle, with
/// `stages`, and checks each against the frame `render_with` draws with the same stages: the
/// same 8-bit colour, the same float colour, the same triangle.
fn assert_traces_match_the_render<S: Stages>(
    stages: &S,
    scene: &Assets,
    size: (u32, u32),
    angles: &[f32],
    count: usize,
) {
    let mut rng = Lcg(2024);
    let mut checked = 0;
    for shader in Shader::ALL {
        for mode in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            for &angle in angles {
                let f = frame(size.0, size.1, angle, mode);
                let fb = render_with(stages, shader, scene.inputs(), &f).unwrap().framebuffer;
                let img = fb.to_image();
                let covered: Vec<(u32, u32)> = img
                    .enumerate_pixels()
                    .map(|(x, y, _)| (x, y))
                    .filter(|&(x, y)| fb.covered(x, f.height - 1 - y))
                    .collect();
                assert!(covered.len() > 500, "{shader:?} at {angle}°: only {} pixels covered", covered.len());
                for _ in 0..count {
                    let (x, y) = covered[rng.below(covered.len() as u32) as usize];
                    let t = trace(stages, shader, scene.inputs(), &f, (x, y)).unwrap();
                    let j = f.height - 1 - y;
                    let what = format!("{shader:?} {mode:?} {angle}° pixel ({x}, {y})");
                    assert!(t.covered, "{what}: the trace says uncovered");
                    assert_eq!(t.colour, img.get_pixel(x, y).0, "{what}: 8-bit colour");
                    assert_eq!(t.linear, fb.get(x, j), "{what}: float colour");
                    assert_eq!(t.triangle, Some(fb.id[fb.index(x, j)] as usize), "{what}: triangle");
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, Shader::ALL.len() * 2 * angles.len() * count);
}

#[test]
fn the_traced_colour_is_the_rendered_pixel_on_random_covered_pixels() {
    assert_traces_match_the_render(&Reference, &Assets::own(), (160, 120), &[0.0, 37.0, 140.0, 251.0], 12);
}

#[test]
fn the_traced_colour_is_the_rendered_pixel_through_the_readable_stage_bodies_too() {
    // Not the reference's fast paths: per-pixel `inside`, `barycentric`, `perspective_weights`
    // and the viewport matrix, as a learner's stages run.
    assert_traces_match_the_render(&ReadableReference, &Assets::own(), (97, 61), &[140.0], 8);
}

#[test]
#[ignore = "needs the GAMES101 data in TUTOR_GAMES101_DIR"]
fn the_traced_colour_is_the_rendered_pixel_on_spot() {
    let dir = PathBuf::from(std::env::var_os("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR"));
    let spot = Assets::load(
        &dir.join("spot_triangulated_good.obj"),
        &dir.join("spot_texture.png"),
        &dir.join("hmap.jpg"),
    );
    assert_traces_match_the_render(&Reference, &spot, (700, 700), &[140.0, 37.0], 25);
}

fn values<'a>(t: &'a Trace, name: &str) -> Vec<&'a [(&'static str, Value)]> {
    t.steps.iter().filter(|s| s.name == name).map(|s| s.values.as_slice()).collect()
}

fn get<'a>(values: &'a [(&'static str, Value)], key: &str) -> &'a Value {
    &values.iter().find(|(k, _)| *k == key).unwrap_or_else(|| panic!("no value {key}")).1
}

fn vector(v: &Value) -> Vec<f32> {
    match v {
        Value::Vector(v) => v.clone(),
        Value::Number(x) => vec![*x],
        other => panic!("not numbers: {other:?}"),
    }
}

#[test]
fn the_centre_pixel_of_the_sphere_has_the_hand_worked_numbers() {
    let scene = Assets::own();
    let f = frame(200, 200, 140.0, Interpolation::PerspectiveCorrect);
    let t = trace(&Reference, Shader::Phong, scene.inputs(), &f, (100, 99)).unwrap();
    assert!(t.covered);
    // Image row 99 of 200 is screen row 200 − 1 − 99 = 100, centre (100.5, 100.5).
    assert_eq!(get(values(&t, "pixel")[0], "screen pixel"), &Value::Ints(vec![100, 100]));
    // (1.5) cot(45°/2) = 2.414214 on the diagonal, −1 in the w row.
    let Value::Rows(p) = get(values(&t, "perspective")[0], "clip_from_view") else { panic!() };
    assert!((p[0][0] - 2.414214).abs() < 1e-5 && p[3][2] == -1.0, "{p:?}");
    // (1.7), (1.6) Each screen vertex is (x/w + 1)·W/2, (y/w + 1)·H/2 of its clip vertex.
    for (clip, screen) in values(&t, "vertex stage").iter().zip(values(&t, "screen vertices")) {
        let (Value::Rows(c), Value::Rows(s)) = (get(clip, "p_clip"), get(screen, "p_screen")) else {
            panic!()
        };
        for k in 0..3 {
            assert!((s[k][0] - (c[k][0] / c[k][3] + 1.0) * 100.0).abs() < 1e-3, "{c:?} → {s:?}");
            assert!((s[k][1] - (c[k][1] / c[k][3] + 1.0) * 100.0).abs() < 1e-3, "{c:?} → {s:?}");
        }
    }
    // The sphere has a front and a back: two covered candidates; the first stored depth is +∞
    // and the front (nearer, smaller z) is the one kept.
    let depth = values(&t, "depth test");
    assert_eq!(depth.len(), 2, "{depth:?}");
    assert_eq!(get(depth[0], "stored"), &Value::Number(f32::INFINITY));
    // The winner's weights sum to 1, and the front of a radius-2.5 sphere 10 away is 7.5 away.
    let w = values(&t, "perspective weights")[0];
    let (bary, weights) = (vector(get(w, "α β γ")), vector(get(w, "weights")));
    assert!(
        (bary.iter().sum::<f32>() - 1.0).abs() < 1e-5 && (weights.iter().sum::<f32>() - 1.0).abs() < 1e-5
    );
    let z = vector(get(w, "Z (3.3)"))[0];
    assert!((z - 7.5).abs() < 0.05, "view depth {z}");
    // At the centre the normal faces the camera: n ≈ (0, 0, 1).
    let n = vector(get(values(&t, "unit normal")[0], "n"));
    assert!(n[2] > 0.99 && (n.iter().map(|c| c * c).sum::<f32>() - 1.0).abs() < 1e-5, "{n:?}");
    // Two lights, each with its three terms; La = ka·Ia = 0.005·10 = 0.05.
    let ambient = values(&t, "ambient");
    assert_eq!(ambient.len(), 2);
    assert!(vector(get(ambient[0], "La")).iter().all(|&c| (c - 0.05).abs() < 1e-6));
    // The colour is the sum of the six terms (the ambient counted once per light).
    let sum: Vec3 = ["ambient", "diffuse", "specular"]
        .iter()
        .flat_map(|name| values(&t, name))
        .map(|v| Vec3::from_slice(&vector(&v.last().unwrap().1)))
        .sum();
    assert!((sum - t.linear).abs().max_element() < 1e-6, "{sum} against {}", t.linear);
}

#[test]
fn an_uncovered_pixel_says_covered_false_and_why_each_candidate_missed() {
    let scene = Assets::own();
    let f = frame(160, 120, 140.0, Interpolation::PerspectiveCorrect);
    let corner = trace(&Reference, Shader::Phong, scene.inputs(), &f, (0, 0)).unwrap();
    assert!(!corner.covered && corner.triangle.is_none());
    assert_eq!(corner.colour, [0, 0, 0]);
    assert_eq!(get(values(&corner, "bounding box")[0], "candidates"), &Value::Int(0));
    assert!(json(&corner).contains("\"covered\":false"));
    // Just outside the silhouette some boxes hold the pixel but no triangle covers it.
    let fb = render_with(&Reference, Shader::Phong, scene.inputs(), &f).unwrap().framebuffer;
    let beside_the_silhouette = (25..100).step_by(10).flat_map(|row| {
        let edge = (0..f.width).rev().find(|&x| fb.covered(x, f.height - 1 - row)).unwrap();
        (edge + 1..edge + 4).map(move |x| (x, row))
    });
    let t = beside_the_silhouette
        .map(|p| trace(&Reference, Shader::Phong, scene.inputs(), &f, p).unwrap())
        .find(|t| !values(t, "inside").is_empty())
        .expect("a box holds a pixel just right of the silhouette");
    assert!(!t.covered && t.colour == [0, 0, 0]);
    let inside = values(&t, "inside");
    for v in inside {
        assert_eq!(get(v, "covered"), &Value::Bool(false));
        let Value::Text(why) = get(v, "missed because") else { panic!() };
        assert!(why.contains("outside E"), "{why}");
    }
    assert!(values(&t, "depth test").is_empty());
}

#[test]
fn the_json_has_the_documented_fields() {
    let scene = Assets::own();
    let f = frame(160, 120, 140.0, Interpolation::Naive);
    let t = trace(&Reference, Shader::Bump, scene.inputs(), &f, (80, 60)).unwrap();
    let doc: serde_json::Value = serde_json::from_str(&json(&t)).unwrap();
    assert_eq!(doc["pixel"], serde_json::json!([80, 60]));
    assert_eq!(doc["covered"], serde_json::json!(true));
    assert_eq!(doc["colour"], serde_json::json!(t.colour));
    let stages = doc["stages"].as_array().unwrap();
    assert_eq!(stages.len(), t.steps.len());
    assert!(stages.iter().all(|s| s["stage"].is_string() && s["values"].is_object()));
    let tbn = stages.iter().find(|s| s["stage"] == "tbn").unwrap();
    assert_eq!(tbn["tag"], "6.4");
    assert_eq!(tbn["function"], "tbn");
    assert_eq!(tbn["values"]["n"].as_array().unwrap().len(), 3);
    let depth = stages.iter().find(|s| s["stage"] == "depth test").unwrap();
    assert_eq!(depth["values"]["stored"], "inf");
    // Three height reads, one texel further along u, then along v.
    let reads: Vec<_> = stages.iter().filter(|s| s["stage"] == "texel index").collect();
    assert_eq!(reads.len(), 3);
    let texel = |k: usize| {
        reads[k]["values"]["texel"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_i64().unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(texel(1)[0], texel(0)[0] + 1);
    assert_eq!(texel(2)[1], texel(0)[1] - 1, "v + 1/h is one texel row up the image");
    assert!(text(&t).contains("perturbed normal (6.3)"));
}

/// The stages of the reference, except the ones given, which are `wrong`'s.
fn all_but(replaced: &[Stage]) -> StageSet {
    StageSet::ALL.and(replaced.iter().copied().collect::<StageSet>().complement())
}

/// Perspective weights that forget to correct: the screen weights.
struct ScreenWeights;
impl Stages for ScreenWeights {
    fn perspective_weights(&self, bary_screen: Vec3, _w: Vec3) -> Vec3 {
        bary_screen
    }
    fn reference_stages(&self) -> StageSet {
        all_but(&[Stage::PerspectiveWeights])
    }
}

/// A depth test that keeps the farther fragment.
struct Reversed;
impl Stages for Reversed {
    fn depth_test(&self, z: f32, stored_z: f32) -> bool {
        stored_z == f32::INFINITY || z > stored_z
    }
    fn reference_stages(&self) -> StageSet {
        all_but(&[Stage::DepthTest])
    }
}

/// Row ⌊v·H⌋: the texture upside down.
struct NoVFlip;
impl Stages for NoVFlip {
    fn texel_index(&self, uv: Vec2, width: u32, height: u32) -> (u32, u32) {
        let uv = uv.clamp(Vec2::ZERO, Vec2::ONE);
        let col = ((uv.x * width as f32) as u32).min(width - 1);
        (col, ((uv.y * height as f32) as u32).min(height - 1))
    }
    fn reference_stages(&self) -> StageSet {
        all_but(&[Stage::TexelIndex])
    }
}

/// α, β, γ handed out in the wrong order.
struct Rotated;
impl Stages for Rotated {
    fn barycentric(&self, tri: [Vec2; 3], p: Vec2) -> Vec3 {
        let b = ReadableReference.barycentric(tri, p);
        Vec3::new(b.y, b.z, b.x)
    }
    fn reference_stages(&self) -> StageSet {
        all_but(&[Stage::Barycentric])
    }
}

/// A viewport that forgets the offset: NDC 0 lands on the image's corner.
struct NoOffset;
impl Stages for NoOffset {
    fn viewport(&self, width: u32, height: u32) -> Mat4 {
        Mat4::from_scale(Vec3::new(width as f32 / 2.0, height as f32 / 2.0, 1.0))
    }
    fn reference_stages(&self) -> StageSet {
        all_but(&[Stage::Viewport])
    }
}

#[test]
fn each_wrong_stage_is_named_as_the_first_difference() {
    let scene = Assets::own();
    let f = frame(160, 120, 140.0, Interpolation::PerspectiveCorrect);
    let at =
        |stages: &dyn Stages, shader: Shader| trace(stages, shader, scene.inputs(), &f, (70, 52)).unwrap();
    let reference = |shader| at(&Reference, shader);
    assert_eq!(first_difference(&reference(Shader::Texture), &reference(Shader::Texture)), None);
    let cases: [(&dyn Stages, Shader, &str, Stage); 5] = [
        (&ScreenWeights, Shader::Phong, "perspective weights (3.2)", Stage::PerspectiveWeights),
        (&Reversed, Shader::Normal, "depth test (2.7)", Stage::DepthTest),
        (&NoVFlip, Shader::Texture, "texel index (5.1)", Stage::TexelIndex),
        (&Rotated, Shader::Phong, "barycentric (2.2)", Stage::Barycentric),
        (&NoOffset, Shader::Phong, "viewport (1.6)", Stage::Viewport),
    ];
    for (wrong, shader, heading, stage) in cases {
        let d = first_difference(&at(wrong, shader), &reference(shader))
            .unwrap_or_else(|| panic!("{heading}: no difference found"));
        assert_eq!((d.step.as_str(), d.function), (heading, Some(stage)), "{d}");
        assert_ne!(d.yours, d.reference);
        let line = d.to_string();
        assert!(line.starts_with(&format!("first difference: {heading} — yours (")), "{line}");
        assert!(line.contains("), reference ("), "{line}");
    }
    // The forgotten correction: the screen weights where the corrected ones should be.
    let d = first_difference(&at(&ScreenWeights, Shader::Phong), &reference(Shader::Phong)).unwrap();
    let w = values(&reference(Shader::Phong), "perspective weights")[0].to_vec();
    assert_eq!(
        d.value,
        format!(
            "weights of triangle {}",
            match get(&w, "triangle") {
                Value::Int(t) => *t,
                _ => -1,
            }
        )
    );
    assert_eq!(d.yours, get(&w, "α β γ").to_string());
}

#[test]
fn the_readable_stage_bodies_trace_like_the_reference_within_the_tolerance() {
    let scene = Assets::own();
    let f = frame(160, 120, 140.0, Interpolation::PerspectiveCorrect);
    for (x, y) in [(70, 52), (80, 60), (95, 40)] {
        for shader in Shader::ALL {
            let readable = trace(&ReadableReference, shader, scene.inputs(), &f, (x, y)).unwrap();
            let reference = trace(&Reference, shader, scene.inputs(), &f, (x, y)).unwrap();
            assert_eq!(first_difference(&readable, &reference), None, "{shader:?} at ({x}, {y})");
        }
    }
}

#[test]
fn the_command_prints_text_json_and_a_closeup_of_the_pixel_render_writes() {
    let dir = common::scratch("trace", "cli");
    let (png, closeup) = (dir.join("frame.png"), dir.join("closeup.png"));
    let flags = ["--shader", "texture", "--size", "200x150", "--angle", "-20", "--interp", "naive"];
    let o = common::tutor(&[&["render", "-o", png.to_str().unwrap()], &flags[..]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let frame = image::open(&png).unwrap().to_rgb8();
    let o = common::tutor(&[&["trace", "90", "70", "--json"], &flags[..]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["colour"], serde_json::json!(frame.get_pixel(90, 70).0));
    assert_eq!(doc["covered"], serde_json::json!(true));
    let o = common::tutor(&[&["trace", "90", "70", "-o", closeup.to_str().unwrap()], &flags[..]].concat());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let [r, g, b] = frame.get_pixel(90, 70).0;
    assert!(out.lines().next().unwrap().ends_with(&format!("rgb ({r}, {g}, {b})")), "{out}");
    for heading in [
        "vertex stage (1.1)",
        "edge functions (2.1)",
        "inside (2.3)",
        "depth test",
        "texel index (5.1)",
        "specular (4.3)",
    ] {
        assert!(out.lines().any(|l| l.starts_with(heading)), "no {heading} in\n{out}");
    }
    assert!(out.contains(&format!("rgb              {r} {g} {b}")), "{out}");
    // 19×19 pixels at 26× beside the numbers.
    let img = image::open(&closeup).unwrap();
    assert!(img.width() > 19 * 26 && img.height() >= 19 * 26, "{}x{}", img.width(), img.height());
}

#[test]
fn bad_input_gets_one_line_and_a_non_zero_exit() {
    let o = common::tutor(&["trace", "200", "10", "--shader", "phong", "--size", "200x150"]);
    common::assert_fails_in_one_line(&o, "pixel (200, 10) is outside the 200x150 image");
    let o = common::tutor(&["trace", "10", "-1", "--shader", "phong", "--size", "200x150"]);
    common::assert_fails_in_one_line(&o, "outside the 200x150 image");
    let o = common::tutor(&["trace", "ten", "10", "--shader", "phong"]);
    common::assert_fails_in_one_line(&o, "X must be a whole number of pixels");
    let o = common::tutor(&["trace", "10", "4.5", "--shader", "phong"]);
    common::assert_fails_in_one_line(&o, "Y must be a whole number of pixels");
    let o = common::tutor(&["trace", "10", "10", "--shader", "phong", "--model", "/no/such/model.obj"]);
    common::assert_fails_in_one_line(&o, "/no/such/model.obj");
    let o = common::tutor(&["trace", "10", "10", "--shader", "phong", "-o", "/no/such/dir/x.png"]);
    common::assert_fails_in_one_line(&o, "cannot write");
}

#[test]
fn trace_and_render_use_the_frames_own_kh_kn_exponent_and_light() {
    let mesh = tutor::assets::mesh("sphere.obj").unwrap();
    let map = tutor::assets::texture("bricks_height.png").unwrap();
    let inputs = Inputs { mesh: &mesh, texture: None, height_map: Some(&map) };
    let course = tutor::games101::COURSE;
    let mut scene = tutor::games101::Scene {
        kh: 0.5,
        kn: 0.05,
        material: tutor::shading::Material { p: 20.0, ..course.material },
        ..course
    };
    scene.lights[0].position = Vec3::new(-20.0, -10.0, 20.0);
    let frame = Frame { width: 64, height: 64, scene, ..Frame::default() };
    let t = trace(&Reference, Shader::Displacement, inputs, &frame, (30, 34)).unwrap();
    let step = |name: &str| t.steps.iter().find(|s| s.name == name).unwrap();
    assert_eq!(step("height differences").get("kh kn"), Some(&Value::Vector(vec![0.5, 0.05])));
    assert_eq!(step("shading point").get("exponent"), Some(&Value::Number(20.0)));
    assert_eq!(step("shading vectors").get("position"), Some(&Value::Vector(vec![-20.0, -10.0, 20.0])));
    let img = render_with(&Reference, Shader::Displacement, inputs, &frame).unwrap().framebuffer.to_image();
    assert_eq!(t.colour, img.get_pixel(30, 34).0);
    let default = Frame { scene: course, ..frame };
    let img_default = render_with(&Reference, Shader::Displacement, inputs, &default).unwrap();
    assert_ne!(img, img_default.framebuffer.to_image(), "the scene's numbers change the frame");
}
