//! Embeds the message catalogue: every `i18n/<lang>/*.ftl` file becomes one entry of
//! `$OUT_DIR/catalogue.rs`, so adding a language is adding a folder of files, not editing code.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("i18n");
    println!("cargo:rerun-if-changed={}", root.display());
    let mut files = Vec::new();
    let mut langs: Vec<_> = std::fs::read_dir(&root)
        .expect("i18n/ exists")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .collect();
    langs.sort_by_key(|e| e.file_name());
    for lang in langs {
        println!("cargo:rerun-if-changed={}", lang.path().display());
        let mut ftl: Vec<_> = std::fs::read_dir(lang.path())
            .expect("a language folder can be read")
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "ftl"))
            .collect();
        ftl.sort();
        for path in ftl {
            println!("cargo:rerun-if-changed={}", path.display());
            let name = lang.file_name().to_string_lossy().into_owned();
            let file = path.file_name().unwrap().to_string_lossy().into_owned();
            files.push((name, file, path));
        }
    }
    let mut out = String::from("/// (language folder, file name, text) of every catalogue file.\n");
    out.push_str("pub static FILES: &[(&str, &str, &str)] = &[\n");
    for (lang, file, path) in files {
        let _ = writeln!(out, "    ({lang:?}, {file:?}, include_str!({:?})),", path.display().to_string());
    }
    out.push_str("];\n");
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap()).join("catalogue.rs");
    std::fs::write(dest, out).expect("OUT_DIR can be written");
}
