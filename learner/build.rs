//! Points each lesson's program at your file: `learner/lessonN.rs`, or the same file in the
//! folder `TUTOR_LEARNER_DIR` names. Absolute paths, so that the compiler's messages name your
//! file where you can open it.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=TUTOR_LEARNER_DIR");
    println!("cargo:rerun-if-changed=build.rs");
    let here = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let dir = std::env::var_os("TUTOR_LEARNER_DIR").map(|d| here.join(d)).unwrap_or(here);
    let dir = dir.canonicalize().unwrap_or(dir);
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    for n in 1..=7 {
        let file = dir.join(format!("lesson{n}.rs"));
        let module = format!("#[path = {:?}]\npub mod lesson{n};\n", file.display().to_string());
        std::fs::write(out.join(format!("lesson{n}.rs")), module).expect("OUT_DIR can be written");
    }
}
