//! Interrupted and concurrent runs (issue 19), with real signals: SIGINT and SIGTERM remove the
//! run's temporaries and keep the previous outputs; stale temporaries of a killed run are removed
//! by the next run (only our pattern, only if the process is gone); a second run into a folder in
//! use fails with a clear message.
#![cfg(unix)]

use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Samples of the long trial: enough that `analyze` (debug build) writes for well over the
/// time it takes to notice its temporary file.
const LONG_SAMPLES: usize = 400_000;
/// How long a test waits for the temporary file to appear before it calls the run too fast.
const WAIT: Duration = Duration::from_secs(60);

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("copzmp-interrupt-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A trial of `n` samples at 1 kHz in `dir/n/`: a CoM trajectory and two world-wrench contacts.
fn write_trial(dir: &Path, n: usize) -> PathBuf {
    use std::fmt::Write as _;
    let dir = &dir.join(n.to_string());
    std::fs::create_dir_all(dir).unwrap();
    let (mut com, mut truth) = (
        String::from("time,com.x,com.y,com.z,com.ax,com.ay,com.az\n"),
        String::from("time,left.fx,left.fy,left.fz,left.mx,left.my,left.mz,right.fx,right.fy,right.fz,right.mx,right.my,right.mz\n"),
    );
    for i in 0..n {
        let t = i as f64 * 1e-3;
        let x = 0.02 * (t * 3.0).sin();
        let _ = writeln!(com, "{t},{x},0,0.9,0,0,0");
        let f = 60.0 * 9.81 / 2.0;
        let _ = writeln!(
            truth,
            "{t},0,0,{f},{},{},0,0,0,{f},{},{},0",
            0.1 * f,
            -x * f,
            -0.1 * f,
            -x * f
        );
    }
    std::fs::write(dir.join("com.csv"), com).unwrap();
    std::fs::write(dir.join("truth.csv"), truth).unwrap();
    let foot = "[[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]";
    let toml = format!(
        "[trial]\nname = \"long\"\n\n[body]\nfile = \"com.csv\"\nmass = 60.0\n\n[[contact]]\nname = \"left\"\nfootprint = {foot}\nsensor = {{ kind = \"world_wrench\", file = \"truth.csv\" }}\n\n[[contact]]\nname = \"right\"\nfootprint = {foot}\nsensor = {{ kind = \"world_wrench\", file = \"truth.csv\" }}\n"
    );
    let path = dir.join("long.toml");
    std::fs::write(&path, toml).unwrap();
    path
}

fn analyze(trial: &Path, out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_copzmp"));
    c.args(["analyze", "--no-plots", "--no-zmp-area"])
        .arg(trial)
        .arg("-o")
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

/// Files of `dir` whose name starts with `.` (temporaries, locks).
fn hidden(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    v.sort();
    v
}

fn signal(child: &Child, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{name} failed");
}

/// Waits until `child` has a temporary file in `dir`; `false` if it ended first.
fn wait_for_temporary(child: &mut Child, dir: &Path) -> bool {
    let pattern = format!(".tmp-{}", child.id());
    let start = Instant::now();
    while start.elapsed() < WAIT {
        if hidden(dir).iter().any(|n| n.ends_with(&pattern)) {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    false
}

#[test]
fn sigint_and_sigterm_remove_temporaries_and_keep_previous_outputs() {
    let dir = scratch("signals");
    let trial = write_trial(&dir, LONG_SAMPLES);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("timeseries.csv"), "previous\n").unwrap();
    for (name, number) in [("INT", 2), ("TERM", 15)] {
        let mut child = analyze(&trial, &out).spawn().unwrap();
        assert!(
            wait_for_temporary(&mut child, &out),
            "SIG{name}: the run ended before its temporary file was seen"
        );
        signal(&child, name);
        let status = child.wait().unwrap();
        assert_eq!(status.signal(), Some(number), "SIG{name}: {status:?}");
        assert_eq!(
            hidden(&out),
            Vec::<String>::new(),
            "SIG{name} left files behind"
        );
        assert_eq!(
            std::fs::read_to_string(out.join("timeseries.csv")).unwrap(),
            "previous\n",
            "SIG{name}: the previous output changed"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The PID of a process that has ended (and was reaped).
fn dead_pid() -> u32 {
    let mut c = Command::new("true").spawn().unwrap();
    let pid = c.id();
    c.wait().unwrap();
    pid
}

#[test]
fn stale_temporaries_of_a_killed_run_are_removed_by_the_next_run() {
    let dir = scratch("stale");
    let trial = write_trial(&dir, 200);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    // A run killed with SIGKILL: its temporary stays behind.
    let mut child = analyze(&write_trial(&dir, LONG_SAMPLES), &out)
        .spawn()
        .unwrap();
    assert!(wait_for_temporary(&mut child, &out), "the run ended first");
    let killed = child.id();
    signal(&child, "KILL");
    child.wait().unwrap();
    let left: Vec<String> = hidden(&out)
        .into_iter()
        .filter(|n| n.ends_with(&format!(".tmp-{killed}")))
        .collect();
    assert!(
        !left.is_empty(),
        "SIGKILL cannot be handled: a temporary must be left"
    );
    // Others that must stay: a live process's (ours), and files not of our pattern.
    let live = format!(".summary.json.tmp-{}", std::process::id());
    std::fs::write(out.join(&live), "live").unwrap();
    std::fs::write(out.join("notes.tmp-1"), "mine").unwrap();
    std::fs::write(
        out.join(format!(".x.tmp-{}z", dead_pid())),
        "not our pattern",
    )
    .unwrap();
    let done = analyze(&trial, &out).output().unwrap();
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let after = hidden(&out);
    for name in &left {
        assert!(!after.contains(name), "{name} was not removed: {after:?}");
    }
    assert!(after.contains(&live), "{after:?}");
    assert!(out.join("notes.tmp-1").exists());
    assert_eq!(after.len(), 2, "{after:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_second_run_into_a_folder_in_use_fails_clearly() {
    let dir = scratch("lock");
    let trial = write_trial(&dir, 200);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    // Held by a live run (this test process stands in for it).
    std::fs::write(
        out.join(".copzmp.lock"),
        format!("{}\n", std::process::id()),
    )
    .unwrap();
    let second = analyze(&trial, &out).output().unwrap();
    assert_eq!(second.status.code(), Some(2));
    let err = String::from_utf8_lossy(&second.stderr);
    assert!(
        err.contains("in use by another copzmp run")
            && err.contains(&format!("PID {}", std::process::id())),
        "{err}"
    );
    assert!(!out.join("timeseries.csv").exists());
    // A lock left by a run that is gone is taken over, and released at the end.
    std::fs::write(out.join(".copzmp.lock"), format!("{}\n", dead_pid())).unwrap();
    let third = analyze(&trial, &out).output().unwrap();
    assert!(
        third.status.success(),
        "{}",
        String::from_utf8_lossy(&third.stderr)
    );
    assert!(out.join("timeseries.csv").exists());
    assert_eq!(hidden(&out), Vec::<String>::new());
    // Two real runs at once: the second fails while the first runs.
    let long = write_trial(&dir, LONG_SAMPLES);
    let mut first = analyze(&long, &out).spawn().unwrap();
    assert!(
        wait_for_temporary(&mut first, &out),
        "the first run ended first"
    );
    let second = analyze(&trial, &out).output().unwrap();
    assert_eq!(second.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&second.stderr).contains(&format!("PID {}", first.id())));
    signal(&first, "TERM");
    first.wait().unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn zmp_sigterm_removes_its_temporary() {
    use std::fmt::Write as _;
    let dir = scratch("zmp");
    let urdf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/bad_inputs/recording/data/leg.urdf");
    let mut motion = String::from("time,hip\n");
    // Fewer samples than `analyze` needs: `zmp` writes at the end, so only the write is timed.
    for i in 0..150_000 {
        let t = i as f64 * 1e-3;
        let _ = writeln!(motion, "{t},{}", 0.3 * (2.0 * t).sin());
    }
    std::fs::write(dir.join("motion.csv"), motion).unwrap();
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .args(["zmp", "--fixed-base", "--model"])
        .arg(&urdf)
        .arg("--motion")
        .arg(dir.join("motion.csv"))
        .arg("-o")
        .arg(out.join("zmp.csv"))
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    assert!(
        wait_for_temporary(&mut child, &out),
        "the run ended before its temporary was seen"
    );
    signal(&child, "TERM");
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(15), "{status:?}");
    assert_eq!(hidden(&out), Vec::<String>::new());
    assert!(!out.join("zmp.csv").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// `n` trials named `t0…` of `samples` samples each, in `dir/batch/`.
fn write_batch(dir: &Path, n: usize, samples: usize) -> PathBuf {
    let batch = dir.join("batch");
    std::fs::create_dir_all(&batch).unwrap();
    let data = write_trial(dir, samples);
    let text = std::fs::read_to_string(&data).unwrap();
    let folder = data.parent().unwrap().display().to_string();
    for i in 0..n {
        let t = text
            .replace("name = \"long\"", &format!("name = \"t{i}\""))
            .replace("\"com.csv\"", &format!("\"{folder}/com.csv\""))
            .replace("\"truth.csv\"", &format!("\"{folder}/truth.csv\""));
        std::fs::write(batch.join(format!("t{i}.toml")), t).unwrap();
    }
    batch
}

fn status_column(out: &Path) -> Vec<String> {
    std::fs::read_to_string(out.join("summaries.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().to_owned())
        .collect()
}

#[test]
fn interrupted_batch_finishes_running_trials_and_writes_marked_summaries() {
    let dir = scratch("batch");
    let batch = write_batch(&dir, 3, 150_000);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let mut child = analyze(&batch, &out)
        .env("RAYON_NUM_THREADS", "1")
        .spawn()
        .unwrap();
    let first = out.join("t0");
    let start = Instant::now();
    while !first.is_dir() && start.elapsed() < WAIT {
        std::thread::sleep(Duration::from_millis(2));
    }
    assert!(
        wait_for_temporary(&mut child, &first),
        "the first trial ended first"
    );
    signal(&child, "INT");
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(2), "{status:?}");
    assert_eq!(status_column(&out), ["ok", "interrupted", "interrupted"]);
    assert!(
        first.join("timeseries.csv").exists(),
        "the running trial finished"
    );
    assert!(!out.join("t1").join("timeseries.csv").exists());
    assert_eq!(hidden(&out), Vec::<String>::new());
    assert_eq!(hidden(&first), Vec::<String>::new());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn skip_done_recomputes_only_trials_with_newer_inputs() {
    let dir = scratch("skip");
    let batch = write_batch(&dir, 2, 300);
    let out = dir.join("out");
    let run = |skip: bool| {
        let mut c = analyze(&batch, &out);
        if skip {
            c.arg("--skip-done");
        }
        let r = c.output().unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    };
    run(false);
    assert_eq!(status_column(&out), ["ok", "ok"]);
    let before = std::fs::read_to_string(out.join("summaries.csv")).unwrap();
    let mtime = |p: PathBuf| std::fs::metadata(p).unwrap().modified().unwrap();
    let t1_time = mtime(out.join("t1/timeseries.csv"));
    std::thread::sleep(Duration::from_millis(20));
    run(true);
    assert_eq!(status_column(&out), ["up_to_date", "up_to_date"]);
    // Same numbers as computed (read back from summary.json).
    let after = std::fs::read_to_string(out.join("summaries.csv")).unwrap();
    assert_eq!(after.replace("up_to_date", "ok"), before);
    assert_eq!(mtime(out.join("t1/timeseries.csv")), t1_time);
    // An input newer than the outputs: that trial only is recomputed.
    std::thread::sleep(Duration::from_millis(20));
    let t0 = batch.join("t0.toml");
    let text = std::fs::read_to_string(&t0).unwrap();
    std::fs::write(&t0, text + "\n").unwrap();
    run(true);
    assert_eq!(status_column(&out), ["ok", "up_to_date"]);
    let _ = std::fs::remove_dir_all(&dir);
}
