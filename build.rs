//! Build script: records the git commit of the source as `RUBGEN_GIT_HASH`
//! (written into every dataset's footer and manifest).
//!
//! * `RUBGEN_GIT_HASH` set in the build environment wins (a build from a
//!   source archive can name its commit);
//! * otherwise, in a git checkout, `git rev-parse HEAD`;
//! * otherwise `unknown`.
//!
//! It reruns when HEAD moves (a commit, a checkout), so a rebuild after a
//! commit recompiles the crate with the new hash; edits that are not
//! committed do not change it.

use std::path::PathBuf;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

fn main() {
    println!("cargo:rerun-if-env-changed=RUBGEN_GIT_HASH");
    if let Ok(hash) = std::env::var("RUBGEN_GIT_HASH") {
        println!("cargo:rustc-env=RUBGEN_GIT_HASH={hash}");
        return;
    }
    let hash = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    if let Some(dir) = git(&["rev-parse", "--git-dir"]) {
        let dir = PathBuf::from(dir);
        println!("cargo:rerun-if-changed={}", dir.join("HEAD").display());
        if let Some(reference) = git(&["symbolic-ref", "-q", "HEAD"]) {
            println!("cargo:rerun-if-changed={}", dir.join(&reference).display());
        }
        println!(
            "cargo:rerun-if-changed={}",
            dir.join("packed-refs").display()
        );
    }
    println!("cargo:rustc-env=RUBGEN_GIT_HASH={hash}");
}
