//! make-dense: writes a bumpy sphere of about N triangles as OBJ, for measuring large scenes
//! (`cargo run --release --bin make-dense -- 1000000 /tmp/sphere_1m.obj`).

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(n), Some(out)) = (args.first().and_then(|n| n.parse::<usize>().ok()), args.get(1)) else {
        eprintln!("usage: make-dense TRIANGLES OUT.obj   (e.g. make-dense 1000000 /tmp/sphere_1m.obj)");
        return ExitCode::FAILURE;
    };
    let mesh = tutor::dense::bumpy_sphere(n);
    let written = std::fs::File::create(out).and_then(|f| tutor::dense::write_obj(&mesh, f));
    match written {
        Ok(()) => {
            println!("wrote {out}: {} triangles, {} vertices", mesh.triangles.len(), mesh.positions.len());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {out}: {e}");
            ExitCode::FAILURE
        }
    }
}
