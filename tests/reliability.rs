//! No input crashes the tool: every reproducer of the fuzzing and fault
//! tests (`tests/reliability/cases/`, each an `args` file and its inputs;
//! `exit` lists the codes it may end with where the table below does
//! not, `stderr` and `not-stderr` lines its error output must and must
//! not hold) ends in a clean exit, and the scenarios that are not files — builds at
//! once to one path, stderr on a full disk, outputs that cannot be
//! written, injected text — behave.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join("legolizer-reliability")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

/// Splits an `args` line as the shell would (no quoting is used in them).
fn words(line: &str, case: &Path) -> Vec<String> {
    line.replace("{CASE}", case.to_str().unwrap())
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

/// Runs the tool under a 6 GB address-space limit (as the fault tests did)
/// and a time limit; `None` when it had to be killed.
fn run_limited(args: &[String], limit: Duration) -> Option<Output> {
    let mut child = Command::new("prlimit")
        .arg("--as=6000000000")
        .arg(env!("CARGO_BIN_EXE_legolizer"))
        .args(args)
        .current_dir(root())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("prlimit (util-linux) runs the tool");
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return Some(child.wait_with_output().unwrap());
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The 1024³ empty binvox of the memory case, too big to ship: run-length
/// pairs (0, 255).
fn make_big_binvox(case: &Path) {
    let n: u64 = 1024 * 1024 * 1024;
    let mut bytes = b"#binvox 1\ndim 1024 1024 1024\ntranslate 0 0 0\nscale 1\ndata\n".to_vec();
    for _ in 0..n / 255 {
        bytes.extend_from_slice(&[0, 255]);
    }
    bytes.extend_from_slice(&[0, (n % 255) as u8]);
    std::fs::write(case.join("g1024.binvox"), bytes).unwrap();
}

/// A Rebrickable CSV of 100,000 distinct parts no library has (1.3 MB),
/// too large to ship.
fn make_many_unknown_parts(case: &Path) {
    let mut csv = String::from("Part,Color,Quantity,Is Spare\n");
    for i in 0..100_000 {
        csv.push_str(&format!("x{i},4,1,False\n"));
    }
    std::fs::write(case.join("i.csv"), csv).unwrap();
}

#[test]
fn every_reproducer_ends_cleanly() {
    let work = scratch("cases");
    copy_dir(&root().join("tests/reliability/cases"), &work);
    let mut cases: Vec<PathBuf> = std::fs::read_dir(&work)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("args").exists())
        .collect();
    cases.sort();
    assert!(cases.len() >= 66, "{} cases", cases.len());
    let mut bad = Vec::new();
    for case in &cases {
        let name = case.file_name().unwrap().to_string_lossy().to_string();
        match name.as_str() {
            "memory-binvox-2^30-maxcells" => make_big_binvox(case),
            "turn3-analyze-devzero" => {
                std::os::unix::fs::symlink("/dev/zero", case.join("z.ldr")).unwrap()
            }
            "turn3-csv-many-unknown" => make_many_unknown_parts(case),
            _ => {}
        }
        let line = std::fs::read_to_string(case.join("args")).unwrap();
        let args = words(&line, case);
        match run_limited(&args, Duration::from_secs(60)) {
            None => bad.push(format!("{name}: HANG")),
            Some(o) => {
                let code = o.status.code();
                let err = String::from_utf8_lossy(&o.stderr);
                if code.is_none() || code == Some(101) || err.contains("panicked at") {
                    bad.push(format!(
                        "{name}: {:?} {}",
                        code,
                        err.lines().next().unwrap_or("")
                    ));
                    continue;
                }
                // What each kind should do: its `exit` file, or the fault
                // tests' table.
                let listed: Option<Vec<i32>> = std::fs::read_to_string(case.join("exit"))
                    .ok()
                    .map(|t| t.split_whitespace().map(|c| c.parse().unwrap()).collect());
                let expected: &[i32] = if let Some(codes) = &listed {
                    codes
                } else if name.starts_with("memory-")
                    || name.starts_with("mut-vox-")
                    || name.starts_with("structured-vox-")
                    || name.starts_with("structured-cfg-")
                    || name == "semantic-out-same-as-input"
                    || name == "semantic-json-empty-cells"
                    || name == "semantic-single-tri"
                {
                    &[1]
                } else {
                    &[0, 1, 3]
                };
                if !expected.contains(&code.unwrap()) {
                    bad.push(format!(
                        "{name}: exit {code:?}, expected {expected:?}: {err}"
                    ));
                }
                if code == Some(1) && !err.contains("fix:") {
                    bad.push(format!("{name}: an error without a fix line: {err}"));
                }
                let lines = |file: &str| {
                    std::fs::read_to_string(case.join(file))
                        .map(|t| t.lines().map(str::to_string).collect::<Vec<_>>())
                        .unwrap_or_default()
                };
                for want in lines("stderr") {
                    if !err.contains(&want) {
                        bad.push(format!("{name}: stderr does not say `{want}`: {err}"));
                    }
                }
                for unwanted in lines("not-stderr") {
                    if err.contains(&unwanted) {
                        bad.push(format!("{name}: stderr says `{unwanted}`: {err}"));
                    }
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {}:\n{}",
        bad.len(),
        cases.len(),
        bad.join("\n")
    );
}

fn legolizer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

#[test]
fn builds_at_once_to_one_path_all_succeed_and_leave_one_whole_file() {
    let dir = scratch("concurrent");
    let out = dir.join("out.ldr");
    let alone = dir.join("alone.ldr");
    let model = "assets/models/stick-figure.obj";
    let o = legolizer(&["build", model, "-o", alone.to_str().unwrap(), "-r", "16"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let children: Vec<_> = (0..4)
        .map(|_| {
            Command::new(env!("CARGO_BIN_EXE_legolizer"))
                .args(["build", model, "-o", out.to_str().unwrap(), "-r", "16"])
                .current_dir(root())
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let expected = std::fs::read(&alone).unwrap();
    let got = std::fs::read(&out).unwrap();
    // The file name is in the header; the rest is byte for byte the same.
    let body = |b: &[u8]| {
        String::from_utf8_lossy(b)
            .lines()
            .skip(2)
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(body(&got), body(&expected));
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 2, "no temporary file left behind: {left:?}");
}

#[test]
fn an_error_with_stderr_on_a_full_disk_still_exits_1() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(["build", "no/such/model.obj", "-o", "x.ldr"])
        .current_dir(std::env::temp_dir())
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn an_output_set_that_cannot_be_written_writes_nothing() {
    let dir = scratch("set");
    let out = dir.join("m.ldr");
    let o = legolizer(&[
        "build",
        "assets/models/heart.obj",
        "-o",
        out.to_str().unwrap(),
        "--parts",
        dir.to_str().unwrap(),
        "-r",
        "8",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        !out.exists(),
        "the model is not written when the parts list cannot be"
    );
    let o = legolizer(&[
        "build",
        "assets/models/heart.obj",
        "-o",
        out.to_str().unwrap(),
        "--report",
        out.with_extension("json").to_str().unwrap(),
        "--parts",
        dir.join("missing/p.csv").to_str().unwrap(),
        "-r",
        "8",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("does not exist"));
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}

#[test]
fn a_binvox_with_a_non_finite_translate_is_refused() {
    let dir = scratch("nan");
    let path = dir.join("n.binvox");
    let mut bytes = b"#binvox 1\ndim 2 2 2\ntranslate nan 0 0\nscale 1\ndata\n".to_vec();
    bytes.extend_from_slice(&[1, 8]);
    std::fs::write(&path, bytes).unwrap();
    let o = legolizer(&[
        "voxelize",
        path.to_str().unwrap(),
        "-o",
        dir.join("n.json").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("translate"), "{err}");
}

#[test]
fn text_written_to_ldraw_cannot_inject_lines() {
    let dir = scratch("inject");
    let config = include_str!("../config/default.ron")
        .replace(
            "author: \"Legolizer\"",
            "author: \"me\\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\"",
        )
        .replace(
            "bricks/basic.ron",
            concat!(env!("CARGO_MANIFEST_DIR"), "/config/bricks/basic.ron"),
        );
    std::fs::write(dir.join("c.ron"), config).unwrap();
    let out = dir.join("o.ldr");
    let o = legolizer(&[
        "build",
        "assets/models/heart.obj",
        "-o",
        out.to_str().unwrap(),
        "--config",
        dir.join("c.ron").to_str().unwrap(),
        "-r",
        "8",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(out).unwrap();
    assert!(
        text.lines()
            .nth(2)
            .unwrap()
            .starts_with("0 Author: me 1 4 0 0 0")
    );
    assert!(text.lines().all(|l| !l.starts_with("1 4 0 0 0 1 0 0 0 1")));
}

#[test]
fn the_longest_legal_file_name_is_written() {
    let dir = scratch("long");
    let name = format!("{}.ldr", "a".repeat(251));
    let out = dir.join(&name);
    let o = legolizer(&[
        "build",
        "assets/models/heart.obj",
        "-o",
        out.to_str().unwrap(),
        "-r",
        "8",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.exists());
}

/// As root (CI runs as root): a sticky, world-writable folder where the
/// model file is the builder's and the wanted list another user's. The
/// wanted list cannot be replaced, so nothing of the set is: the model
/// keeps its old text.
#[cfg(unix)]
#[test]
fn a_set_with_a_file_that_cannot_be_replaced_keeps_the_old_set() {
    use std::os::unix::fs::{MetadataExt, PermissionsExt};
    let dir = scratch("sticky");
    let me = std::fs::metadata(&dir).unwrap().uid();
    assert_eq!(
        me, 0,
        "this test makes files of another user, so it runs as root, as CI does"
    );
    let shared = dir.join("shared");
    std::fs::create_dir(&shared).unwrap();
    std::fs::set_permissions(&shared, std::fs::Permissions::from_mode(0o1777)).unwrap();
    let (ldr, xml) = (shared.join("out.ldr"), shared.join("out.xml"));
    std::fs::write(&ldr, "old model\n").unwrap();
    std::os::unix::fs::chown(&ldr, Some(65534), Some(65534)).unwrap();
    std::fs::write(&xml, "old wanted list\n").unwrap();
    let o = Command::new("setpriv")
        .args(["--reuid=65534", "--regid=65534", "--clear-groups"])
        .arg(env!("CARGO_BIN_EXE_legolizer"))
        .args(["build", "assets/models/heart.obj", "-r", "12", "-o"])
        .arg(&ldr)
        .arg("--bricklink")
        .arg(&xml)
        .current_dir(root())
        .output()
        .expect("setpriv (util-linux) runs the tool as another user");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("out.xml") && err.contains("sticky bit"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&ldr).unwrap(), "old model\n");
    assert_eq!(std::fs::read_to_string(&xml).unwrap(), "old wanted list\n");
    let left: Vec<_> = std::fs::read_dir(&shared)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 2, "no temporary file left behind: {left:?}");
}

/// A run killed during its renames leaves temporaries no one holds; the
/// next write of the same output removes them, and leaves another
/// output's alone.
#[test]
fn temporaries_a_killed_run_left_are_removed_by_the_next_write() {
    let dir = scratch("stale");
    let out = dir.join("m.ldr");
    let build = || {
        let o = legolizer(&[
            "build",
            "assets/models/heart.obj",
            "-r",
            "8",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    };
    build();
    // What the killed run left: a temporary of m.ldr under the name a
    // write of m.ldr gives its temporaries, and one of another file.
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(names, ["m.ldr"]);
    let hour_ago = std::time::SystemTime::now() - Duration::from_secs(3600);
    let leave = |name: &str| {
        let f = std::fs::File::create(dir.join(name)).unwrap();
        f.set_modified(hour_ago).unwrap();
    };
    // FNV-1a of "m.ldr" and of "other.ldr", as the writer tags them.
    let tag = |name: &str| {
        name.bytes().fold(0x811c_9dc5u32, |h, b| {
            (h ^ b as u32).wrapping_mul(0x0100_0193)
        })
    };
    let stale = format!(".legolizer-{:08x}-abc123", tag("m.ldr"));
    let other = format!(".legolizer-{:08x}-abc123", tag("other.ldr"));
    leave(&stale);
    leave(&other);
    build();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    assert_eq!(names, [other, "m.ldr".to_string()]);
}
