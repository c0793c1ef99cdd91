//! Parity with the GAMES101 Assignment 3 reference images. Needs the course's files: set
//! `TUTOR_GAMES101_DIR` to the folder with `spot_triangulated_good.obj`, `spot_texture.png`,
//! `hmap.jpg` and `reference/`. Run with `cargo test --test games101_parity -- --ignored --nocapture`.

use std::path::PathBuf;

use tutor::compare::{compare_best_shift, diff_image};
use tutor::games101::{render, Frame, Inputs, Shader};
use tutor::{Interpolation, Mesh, Texture};

fn data_dir() -> PathBuf {
    PathBuf::from(
        std::env::var_os("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR to the GAMES101 data folder"),
    )
}

/// The share of the reference's covered pixels within 8/255 on every channel that each shader
/// must reach (see the issue: an exact renderer scores 0.990, 0.994, 0.990, 0.910, 0.954).
fn threshold(shader: Shader) -> f64 {
    match shader {
        Shader::Normal | Shader::Phong | Shader::Texture => 0.97,
        Shader::Bump => 0.88,
        Shader::Displacement => 0.93,
    }
}

#[test]
#[ignore = "needs TUTOR_GAMES101_DIR"]
fn games101_renders_match_the_reference_images() {
    let dir = data_dir();
    let mesh = Mesh::load(&dir.join("spot_triangulated_good.obj")).unwrap();
    let texture = Texture::load(&dir.join("spot_texture.png")).unwrap();
    let height_map = Texture::load(&dir.join("hmap.jpg")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("games101");
    std::fs::create_dir_all(&out).unwrap();
    let mut failures = Vec::new();
    println!("shader        naive  (shift)   correct  threshold");
    for shader in Shader::ALL {
        let reference =
            image::open(dir.join("reference").join(format!("{}.png", shader.name()))).unwrap().to_rgb8();
        let mut shares = Vec::new();
        for interpolation in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            let frame = Frame { interpolation, ..Frame::default() };
            let img = render(shader, inputs, &frame).unwrap().framebuffer.to_image();
            let c = compare_best_shift(&reference, &img, 8);
            if interpolation == Interpolation::Naive {
                assert_eq!(c.row_shift, 1, "{}: the framework's one-row offset", shader.name());
                if c.share_within < threshold(shader) {
                    img.save(out.join(format!("{}.actual.png", shader.name()))).unwrap();
                    diff_image(&reference, &img)
                        .save(out.join(format!("{}.diff.png", shader.name())))
                        .unwrap();
                    failures.push(format!(
                        "{}: {:.4} < {}",
                        shader.name(),
                        c.share_within,
                        threshold(shader)
                    ));
                }
            }
            shares.push(c);
        }
        println!(
            "{:<12}  {:.4} ({:+})   {:.4}   {:.2}",
            shader.name(),
            shares[0].share_within,
            shares[0].row_shift,
            shares[1].share_within,
            threshold(shader)
        );
    }
    assert!(
        failures.is_empty(),
        "below the thresholds (actual and diff images in {}): {failures:?}",
        out.display()
    );
}
