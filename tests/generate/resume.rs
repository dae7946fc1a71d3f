//! docs/design.md, section 4.4: an interrupted run leaves no half-written file
//! under a final name, and `--resume` completes it to exactly the data of
//! an uninterrupted run.

use crate::common_generate;
use common_generate::*;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn chunk_records(work: &std::path::Path) -> usize {
    std::fs::read_dir(work)
        .map(|rd| {
            rd.flatten()
                .filter(|e| {
                    let n = e.file_name().to_string_lossy().into_owned();
                    n.starts_with("chunk-") && n.ends_with(".json")
                })
                .count()
        })
        .unwrap_or(0)
}

/// Kill (SIGKILL) a run as soon as two chunks are recorded; nothing final
/// may exist then. One finished chunk file is then damaged. `--resume`
/// keeps the intact chunks and says how many, redoes the damaged one, and
/// the result is byte-identical (equal manifests with their SHA-256 of
/// every file) to an uninterrupted run. A second `--resume` says the shard
/// was complete.
#[test]
fn kill_then_resume_equals_an_uninterrupted_run() {
    let d = scratch("resume");
    let (killed, clean) = (d.join("killed"), d.join("clean"));
    let recipes = small_recipes();
    let r = recipes.to_str().unwrap();
    let args = |out: &std::path::Path| -> Vec<String> {
        [
            "generate",
            "small",
            "--recipes",
            r,
            "--out",
            out.to_str().unwrap(),
            "--threads",
            "1",
            "--chunk-scenarios",
            "2",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect()
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args(&killed))
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let work = killed.join(".work/shard-00000-of-00001");
    let start = Instant::now();
    // Two chunks at least, so that one survives the damage below.
    while chunk_records(&work) < 2 {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no two chunks after 60 s"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "finished before two chunks were seen"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done = chunk_records(&work);
    assert!(
        done < 18,
        "killed before the last of 18 chunks ({done} done)"
    );
    assert!(!killed.join("manifest.json").exists());
    let finals: Vec<String> = tree(&killed)
        .into_iter()
        .filter(|p| !p.starts_with(".work/") && !p.contains("/."))
        .collect();
    assert!(finals.is_empty(), "final files after the kill: {finals:?}");

    // Damage one finished chunk: --resume must notice (checksum) and redo it.
    let chunk = std::fs::read_dir(&work)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .find(|p| p.to_string_lossy().ends_with(".features.train.parquet"))
        .expect("a finished chunk file");
    let mut bytes = std::fs::read(&chunk).unwrap();
    bytes.extend_from_slice(b"damage");
    std::fs::write(&chunk, bytes).unwrap();

    let mut resume = args(&killed);
    resume.push("--resume".into());
    let resume: Vec<&str> = resume.iter().map(String::as_str).collect();
    let said = stderr_ok(&resume);
    let kept = done - 1; // every finished chunk but the damaged one
    assert!(
        said.contains(&format!("resumed: {kept} of 18 chunks kept")),
        "{said}"
    );
    let a: Vec<String> = args(&clean);
    rubgen_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let ma = std::fs::read_to_string(killed.join("manifest.json")).unwrap();
    let mb = std::fs::read_to_string(clean.join("manifest.json")).unwrap();
    assert_eq!(ma, mb);
    assert!(
        !work.exists(),
        "the work directory is removed once the shard is done"
    );
    // A second --resume of a finished shard changes nothing, and says so.
    let said = stderr_ok(&resume);
    assert!(said.contains("was already complete"), "{said}");
    assert!(!said.contains("scenarios/s"), "{said}");
    assert_eq!(
        std::fs::read_to_string(killed.join("manifest.json")).unwrap(),
        ma
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// `--resume` refuses the unfinished work of a different recipe (exit 2).
#[test]
fn resume_refuses_work_of_another_recipe() {
    let d = scratch("resume-other");
    let work = d.join(".work/shard-00000-of-00001");
    std::fs::create_dir_all(&work).unwrap();
    std::fs::write(
        work.join("state.json"),
        r#"{"recipe":"other","recipe_toml":"x","shard":{"index":0,"of":1},"chunk_scenarios":32,"waveforms":false,"schema_version":"1"}"#,
    )
    .unwrap();
    let recipes = small_recipes();
    let out = rubgen(&[
        "generate",
        "small",
        "--recipes",
        recipes.to_str().unwrap(),
        "--out",
        d.to_str().unwrap(),
        "--resume",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("other"));
    std::fs::remove_dir_all(&d).unwrap();
}
