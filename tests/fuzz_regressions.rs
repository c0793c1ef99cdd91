//! Every input a fuzz target crashed on (before it was fixed), replayed through the same
//! checks the target runs (`tutor::fuzz_checks`): `tests/fuzz_regressions/TARGET/*`.

use std::path::Path;

fn replay(target: &str, check: fn(&[u8])) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions").join(target);
    let mut inputs: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    inputs.sort();
    assert!(!inputs.is_empty(), "no inputs in {}", dir.display());
    for input in inputs {
        let bytes = std::fs::read(&input).unwrap();
        let outcome = std::panic::catch_unwind(|| check(&bytes));
        assert!(outcome.is_ok(), "{} fails its checks again", input.display());
    }
}

#[test]
fn clip_space_triangles_that_once_broke_the_draw_pass_its_checks() {
    replay("clip_draw", tutor::fuzz_checks::clip_draw);
}

#[test]
fn obj_files_that_once_broke_the_loader_pass_its_checks() {
    replay("obj_render", tutor::fuzz_checks::obj_render);
}

#[test]
fn images_that_once_broke_texture_lookup_pass_its_checks() {
    replay("image_texture", tutor::fuzz_checks::image_texture);
}

#[test]
fn scene_files_that_once_broke_tutor_raster_pass_its_checks() {
    replay("scene_raster", tutor::fuzz_checks::scene_raster);
}
