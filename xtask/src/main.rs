//! `cargo xtask web --out DIR`: builds the tutor's core (`web/`) for `wasm32-unknown-unknown`
//! and writes the live lessons into DIR — `index.html` and one page per lesson — which open
//! from `file://` with nothing else: the module is inlined as base64 in `tutor-wasm.js`
//! (Chromium refuses to `fetch` a local `.wasm`), and the tutor's assets are inside it.

mod site;

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context};

const USAGE: &str = "usage: cargo xtask web --out DIR

Builds the tutor's core for wasm32-unknown-unknown (install the target once with
`rustup target add wasm32-unknown-unknown`) and writes DIR/index.html and one page per lesson.";

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (command, rest) = args.split_first().map(|(c, r)| (c.as_str(), r)).unwrap_or(("", &[]));
    match (command, rest) {
        ("web", [flag, out]) if flag == "--out" => web(Path::new(out)),
        ("web", [flag]) if flag.starts_with("--out=") => web(Path::new(&flag["--out=".len()..])),
        _ => bail!("{USAGE}"),
    }
}

fn web(out: &Path) -> anyhow::Result<()> {
    let wasm = build_wasm()?;
    let bytes = std::fs::read(&wasm).with_context(|| format!("cannot read {}", wasm.display()))?;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut files = vec![("tutor-wasm.js".to_string(), site::wasm_script(&base64(&bytes)))];
    files.extend(site::pages());
    let mut total = 0;
    for (name, text) in &files {
        let path = out.join(name);
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        total += text.len();
    }
    println!(
        "wrote {} files, {:.2} MB ({:.2} MB of it the module), to {}; open {}",
        files.len(),
        total as f64 / 1e6,
        files[0].1.len() as f64 / 1e6,
        out.display(),
        out.join("index.html").display()
    );
    Ok(())
}

/// `cargo build --release -p tutor-web --target wasm32-unknown-unknown` (no SIMD128: it does not
/// pay, see `.cargo/config.toml`); the path of the module it wrote.
fn build_wasm() -> anyhow::Result<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask/ is in the workspace");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "-p", "tutor-web", "--target", "wasm32-unknown-unknown"])
        .status()
        .context("cannot start cargo")?;
    if !status.success() {
        bail!(
            "the WebAssembly build failed; if the target is missing, install it with \
             `rustup target add wasm32-unknown-unknown`"
        );
    }
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    Ok(target.join("wasm32-unknown-unknown/release/tutor_web.wasm"))
}

/// Standard base64 with padding, what `atob` reads.
fn base64(bytes: &[u8]) -> String {
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

#[cfg(test)]
mod tests {
    use super::base64;

    #[test]
    fn base64_matches_the_rfc_4648_examples() {
        let cases = [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foobar", "Zm9vYmFy")];
        for (plain, encoded) in cases {
            assert_eq!(base64(plain.as_bytes()), encoded);
        }
    }
}
