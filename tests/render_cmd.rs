//! `tutor render` on the tutor's own assets (the GAMES101 parity is in games101_parity.rs):
//! every shader draws a frame, and bad input gets a clear error and writes nothing.

mod common;

use std::path::PathBuf;
use std::process::Command;

#[test]
fn every_shader_draws_the_sphere_centred_on_the_image() {
    let dir = common::scratch("render", "shaders");
    for shader in ["normal", "phong", "texture", "bump", "displacement"] {
        let out = dir.join(format!("{shader}.png"));
        let o =
            common::tutor(&["render", "--shader", shader, "--size", "200x200", "-o", out.to_str().unwrap()]);
        assert!(o.status.success(), "{shader}: {}", String::from_utf8_lossy(&o.stderr));
        let img = image::open(&out).unwrap().to_rgb8();
        let covered: Vec<(u32, u32)> =
            img.enumerate_pixels().filter(|(_, _, p)| p.0 != [0, 0, 0]).map(|(x, y, _)| (x, y)).collect();
        // The unit sphere scaled by 2.5 at distance 10 with a 45° field of view: radius
        // 2.5/√(10² − 2.5²)·cot(22.5°)·100 ≈ 62 px, so about π·62² ≈ 12 000 pixels.
        assert!((10_500..13_500).contains(&covered.len()), "{shader}: {} pixels", covered.len());
        let cx = covered.iter().map(|p| p.0 as f64).sum::<f64>() / covered.len() as f64;
        let cy = covered.iter().map(|p| p.1 as f64).sum::<f64>() / covered.len() as f64;
        assert!((cx - 100.0).abs() < 1.5 && (cy - 100.0).abs() < 1.5, "{shader}: centroid ({cx}, {cy})");
    }
}

#[test]
fn a_model_without_uvs_is_refused_by_the_shaders_that_need_them() {
    let dir = common::scratch("render", "no_uvs");
    let obj = dir.join("flat.obj");
    std::fs::write(&obj, "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let out = dir.join("x.png");
    let o = common::tutor(&[
        "render",
        "--shader",
        "texture",
        "--model",
        obj.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    common::assert_fails_in_one_line(&o, "no texture coordinates");
    assert!(!out.exists());
    let o = common::tutor(&[
        "render",
        "--shader",
        "phong",
        "--model",
        obj.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "phong needs no uvs");
}

#[test]
fn a_missing_or_unreadable_texture_is_named_and_nothing_is_written() {
    let dir = common::scratch("render", "bad_texture");
    let not_image = dir.join("notes.png");
    std::fs::write(&not_image, "not an image").unwrap();
    let out = dir.join("x.png");
    let o = common::tutor(&[
        "render",
        "--shader",
        "texture",
        "--texture",
        not_image.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    common::assert_fails_in_one_line(&o, "notes.png is not a readable image");
    let o = common::tutor(&[
        "render",
        "--shader",
        "bump",
        "--height-map",
        "nowhere/h.jpg",
        "-o",
        out.to_str().unwrap(),
    ]);
    common::assert_fails_in_one_line(&o, "nowhere/h.jpg");
    assert!(!out.exists());
}

#[test]
fn zero_normals_are_counted_and_said_not_drawn_black_silently() {
    let dir = common::scratch("render", "zero_normals");
    let obj = dir.join("zero.obj");
    std::fs::write(&obj, "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n").unwrap();
    let out = dir.join("x.png");
    let o = common::tutor(&[
        "render",
        "--shader",
        "phong",
        "--model",
        obj.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("zero or non-finite normal"), "{text}");
}

#[test]
fn an_unwritable_output_is_reported() {
    let dir = common::scratch("render", "unwritable");
    let file = dir.join("file");
    std::fs::write(&file, "keep").unwrap();
    let o = common::tutor(&["render", "--shader", "normal", "-o", file.join("x.png").to_str().unwrap()]);
    common::assert_fails_in_one_line(&o, "cannot write");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep");
}

#[test]
fn without_an_assets_folder_the_built_in_assets_draw_the_same_frame() {
    let dir = common::scratch("render", "built_in");
    let (on_disk, built_in) = (dir.join("on_disk.png"), dir.join("built_in.png"));
    let args = |out: &PathBuf| {
        ["render", "--shader", "displacement", "--size", "96x72", "-o", out.to_str().unwrap()]
            .map(String::from)
    };
    assert!(common::tutor(&args(&on_disk).each_ref().map(String::as_str)).status.success());
    // An installed tutor whose clone is gone: no folder holds the assets.
    let o = Command::new(env!("CARGO_BIN_EXE_tutor"))
        .args(args(&built_in))
        .env_remove("TUTOR_GAMES101_DIR")
        .env("TUTOR_ASSETS", dir.join("no such folder"))
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (image::open(&on_disk).unwrap().to_rgb8(), image::open(&built_in).unwrap().to_rgb8());
    // The sphere, about π·22² pixels at this size.
    assert!(a.pixels().filter(|p| p.0 != [0, 0, 0]).count() > 1200);
    assert_eq!(a, b, "the built-in sphere and height map draw the frame the files draw");
}
