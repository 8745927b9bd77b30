//! `cargo xtask web`: the wasm build of `apf_viewer` (the `web` profile: fat LTO, one codegen
//! unit, optimised for size), bindgen through the
//! `wasm-bindgen-cli-support` library (no CLI to install), and a self-contained `dist/`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The viewer crate, and the basename of its wasm and JS glue.
const CRATE: &str = "apf_viewer";

/// The static files copied from `web/` into `dist/`.
const STATIC_FILES: &[&str] = &["manifest.json", "icon.svg", "sw.js"];

/// The workspace root of the checkout `cargo xtask` runs in: the nearest directory at or above
/// the working directory whose `Cargo.toml` declares `[workspace]`. The path compiled into the
/// binary is only the fallback: checkouts that share a target directory (a CI clone beside the
/// working copy) share this binary too, and must each work on their own files.
pub fn workspace_root() -> PathBuf {
    let declares_workspace = |dir: &Path| {
        std::fs::read_to_string(dir.join("Cargo.toml"))
            .is_ok_and(|manifest| manifest.lines().any(|line| line.trim() == "[workspace]"))
    };
    std::env::current_dir()
        .ok()
        .and_then(|cwd| {
            cwd.ancestors()
                .find(|dir| declares_workspace(dir))
                .map(Path::to_path_buf)
        })
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .ancestors()
                .nth(2)
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
        })
}

/// Where `dist/` goes.
pub fn dist_dir() -> PathBuf {
    workspace_root().join("dist")
}

/// Cargo's target directory: `$CARGO_TARGET_DIR` or `target/` in the workspace.
pub fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
}

/// The most gzipped bytes the web build may have before CI fails (issue 11's gate). The build
/// measured 2.50 MB when it was set, with resvg left out (the browser rasterises PNGs), the icon
/// fonts subset, WebAssembly SIMD on and everything but the core and the viewer at
/// `opt-level = "z"`; 2.38 MB once eframe's `persistence` (RON) left the browser build.
pub const MAX_GZIPPED_BYTES: usize = 3_000_000;

/// Builds the wasm, runs bindgen and writes `dist/`. Returns the `dist/` path and the gzipped
/// size of the wasm.
pub fn build() -> Result<(PathBuf, usize), String> {
    crate::prerequisites::ensure_wasm_target()?;
    let root = workspace_root();
    let args = [
        "build",
        "--profile",
        "web",
        "--target",
        "wasm32-unknown-unknown",
        "-p",
        CRATE,
        "--lib",
    ];
    println!("==> cargo {}", args.join(" "));
    let status = Command::new(env!("CARGO"))
        .args(args)
        .current_dir(&root)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("the wasm build failed ({status})"));
    }
    let wasm = target_dir(&root)
        .join("wasm32-unknown-unknown/web")
        .join(format!("{CRATE}.wasm"));
    let dist = dist_dir();
    if dist.exists() {
        std::fs::remove_dir_all(&dist)
            .map_err(|e| format!("cannot clear {}: {e}", dist.display()))?;
    }
    std::fs::create_dir_all(&dist).map_err(|e| format!("cannot create {}: {e}", dist.display()))?;
    println!("==> wasm-bindgen {} -> {}", wasm.display(), dist.display());
    let started = std::time::Instant::now();
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(&wasm)
        .out_name(CRATE)
        .web(true)
        .map_err(|e| format!("bindgen: {e}"))?
        .typescript(false)
        .omit_default_module_path(false)
        // The function names (1.4 MB) only serve debuggers; panics still say where they happened.
        .remove_name_section(true)
        .generate(&dist)
        .map_err(|e| format!("bindgen: {e}"))?;
    println!("    bindgen took {:.1} s", started.elapsed().as_secs_f64());
    copy(&root.join("index.html"), &dist.join("index.html"))?;
    for file in STATIC_FILES {
        copy(&root.join("web").join(file), &dist.join(file))?;
    }
    let wasm = std::fs::read(dist.join(format!("{CRATE}_bg.wasm")))
        .map_err(|e| format!("cannot read the built wasm: {e}"))?;
    let gzipped = gzipped_len(&wasm);
    println!(
        "==> dist/ ready: {:.2} MB of wasm, {:.2} MB gzipped (what a server sends)",
        wasm.len() as f64 / 1e6,
        gzipped as f64 / 1e6
    );
    Ok((dist, gzipped))
}

/// The length of `bytes` gzipped at the best compression.
pub fn gzipped_len(bytes: &[u8]) -> usize {
    use std::io::Write as _;
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    // Writing into a Vec cannot fail.
    let _ = encoder.write_all(bytes);
    encoder.finish().map_or(usize::MAX, |gz| gz.len())
}

fn copy(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("cannot copy {} to {}: {e}", from.display(), to.display()))
}

/// `cargo xtask web`.
pub fn run(args: &[String]) -> Result<(), String> {
    if let Some(other) = args.first() {
        return Err(format!("`xtask web` takes no argument, got `{other}`"));
    }
    build().map(|_| ())
}
