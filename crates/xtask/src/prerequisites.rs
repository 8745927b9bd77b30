//! What the gate and the web build need from the machine, checked or set up before use, so that
//! the README's two commands work on their own on a fresh machine: the wasm32 target (added with
//! rustup when missing), the browser test's npm packages (`npm ci` when `node_modules` is
//! missing), Chromium and lavapipe (one line naming the package when missing).

use std::path::Path;
use std::process::Command;

/// The Rust target of the web build.
pub const WASM_TARGET: &str = "wasm32-unknown-unknown";

/// Adds the wasm32 target to the active toolchain when it is missing: rustup does not add a
/// target from `rust-toolchain.toml` to a toolchain that was installed without it.
pub fn ensure_wasm_target() -> Result<(), String> {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let sysroot = String::from_utf8_lossy(&sysroot.stdout).trim().to_owned();
    let installed = Path::new(&sysroot)
        .join("lib/rustlib")
        .join(WASM_TARGET)
        .join("lib")
        .exists();
    if installed {
        return Ok(());
    }
    println!("==> rustup target add {WASM_TARGET} (missing from the toolchain)");
    let status = Command::new("rustup")
        .args(["target", "add", WASM_TARGET])
        .status()
        .map_err(|_| {
            format!("the {WASM_TARGET} target is missing and rustup is not on PATH; add it with `rustup target add {WASM_TARGET}`")
        })?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "`rustup target add {WASM_TARGET}` failed ({status}); add the target by hand"
        ))
    }
}

/// Runs `npm ci` in the browser test's folder when its `node_modules` is missing.
pub fn ensure_npm_packages(tests: &Path) -> Result<(), String> {
    if tests.join("node_modules").exists() {
        return Ok(());
    }
    println!(
        "==> npm ci (in {}: node_modules is missing)",
        tests.display()
    );
    let status = Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund", "--loglevel=error"])
        .current_dir(tests)
        .status()
        .map_err(|_| {
            "npm is not installed; install Debian's `nodejs` and `npm` packages".to_owned()
        })?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`npm ci` in {} failed ({status})", tests.display()))
    }
}

/// Fails with one line naming the Debian package when Chromium is not installed (the browser
/// test drives Debian's `chromium`; `$CHROMIUM` may point at another binary).
pub fn check_chromium() -> Result<(), String> {
    if std::env::var_os("CHROMIUM").is_some() || on_path("chromium") {
        Ok(())
    } else {
        Err("chromium is not installed: the browser test needs it; `apt-get install chromium` (or set $CHROMIUM, or run `cargo xtask ci --no-browser`)".to_owned())
    }
}

/// Fails with one line naming the Debian package when no lavapipe (Mesa's software Vulkan
/// driver) is installed: the kittest snapshot must render, not skip.
pub fn check_lavapipe() -> Result<(), String> {
    let icd_dirs = ["/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d"];
    let found = icd_dirs.iter().any(|dir| {
        std::fs::read_dir(dir).is_ok_and(|entries| {
            entries
                .filter_map(Result::ok)
                .any(|e| e.file_name().to_string_lossy().starts_with("lvp_icd"))
        })
    });
    if found {
        Ok(())
    } else {
        Err("lavapipe is not installed: the headless UI snapshots render with it; `apt-get install mesa-vulkan-drivers libvulkan1`".to_owned())
    }
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(program).is_file()))
}
