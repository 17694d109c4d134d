//! Puts memory.x on the linker's path and links with cortex-m-rt's link.x (bare-metal image
//! only), and embeds the scenario: `{}` (the paper's default case), or the file named by
//! `ERRANT_SCENARIO` at build time.
use std::{env, fs, path::PathBuf};

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-env-changed=ERRANT_SCENARIO");
    if env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("none") {
        fs::copy("memory.x", out.join("memory.x")).unwrap();
        println!("cargo:rustc-link-search={}", out.display());
        println!("cargo:rustc-link-arg-bins=-Tlink.x");
    }
    let scenario = match env::var_os("ERRANT_SCENARIO") {
        Some(path) => {
            println!("cargo:rerun-if-changed={}", PathBuf::from(&path).display());
            fs::read(&path).unwrap_or_else(|e| panic!("ERRANT_SCENARIO {path:?}: {e}"))
        }
        None => b"{}".to_vec(),
    };
    fs::write(out.join("scenario.json"), scenario).unwrap();
}
