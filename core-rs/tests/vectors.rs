//! Reference vectors: every `*.json` in `$OPTFLOWCAM_VECTORS` (default: the copy
//! of the public set in `tests/vectors/`), checked at the **strict** tier of
//! the vectors README by `tests/reference/mod.rs`: every field the schema
//! defines is required and compared, and every spline case runs twice (paper
//! cameras, and the editor's keyframes), counting twice. Prints one line per
//! failing check, then `vectors: N passed, M failed`; exits 1 on any failure or
//! when nothing was checked.
//!
//! Run: `cargo test -p optflowcam-core --test vectors`.

mod reference;

use std::path::PathBuf;

fn main() {
    let dir = std::env::var_os("OPTFLOWCAM_VECTORS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/vectors"));
    let outcome = reference::run(&dir);
    for line in &outcome.lines {
        println!("{line}");
    }
    println!("{}", outcome.summary());
    std::process::exit(outcome.exit_code());
}
