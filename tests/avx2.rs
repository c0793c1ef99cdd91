//! The one-thread draw is compiled a second time with AVX2 and taken where the CPU has it
//! (`src/raster/cpu.rs`); `TUTOR_NO_AVX2` asks for the portable one. Both must make the same
//! bytes, every shader in both interpolations: no fused multiply-add, no reordered sum.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("avx2").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The PNG `tutor render` writes with `args` on one thread, on the AVX2 path or the portable.
fn render(dir: &Path, args: &[&str], portable: bool) -> Vec<u8> {
    let out = dir.join(if portable { "portable.png" } else { "avx2.png" });
    let mut command = Command::new(env!("CARGO_BIN_EXE_tutor"));
    command.args(["render", "--threads", "1", "-o"]).arg(&out).args(args);
    if portable {
        command.env("TUTOR_NO_AVX2", "1");
    } else {
        command.env_remove("TUTOR_NO_AVX2");
    }
    let o = command.output().expect("tutor runs");
    assert!(o.status.success(), "tutor render {args:?}: {}", String::from_utf8_lossy(&o.stderr));
    std::fs::read(&out).expect("the image")
}

fn both_paths_agree(name: &str, extra: &[&str]) {
    #[cfg(target_arch = "x86_64")]
    if !std::is_x86_feature_detected!("avx2") {
        eprintln!("this CPU has no AVX2: both renders take the portable path");
    }
    for shader in ["normal", "phong", "texture", "bump", "displacement"] {
        for interp in ["naive", "correct"] {
            let dir = scratch(&format!("{name}_{shader}_{interp}"));
            let mut args = vec!["--shader", shader, "--interp", interp];
            args.extend_from_slice(extra);
            let (avx2, portable) = (render(&dir, &args, false), render(&dir, &args, true));
            let differing = avx2.iter().zip(&portable).filter(|(a, b)| a != b).count();
            assert!(
                avx2 == portable,
                "{shader}, {interp}: the AVX2 and the portable draw differ ({} and {} bytes, {differing} \
                 bytes differ); both are in {}",
                avx2.len(),
                portable.len(),
                dir.display()
            );
        }
    }
}

#[test]
fn the_avx2_and_the_portable_draw_make_the_same_images_of_the_built_in_model() {
    both_paths_agree("own", &["--size", "320x240"]);
}

#[test]
#[ignore = "needs TUTOR_GAMES101_DIR"]
fn the_avx2_and_the_portable_draw_make_the_same_images_of_spot() {
    let dir = std::env::var("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR");
    both_paths_agree("spot", &["--data", &dir]);
}
