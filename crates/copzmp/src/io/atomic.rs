//! Atomic output files: written to a temporary sibling, flushed, then renamed over the target,
//! so a crash mid-write never leaves a truncated file under the final name.
//!
//! Nothing is left behind:
//! - every temporary of this process is registered while it exists, and
//!   [`remove_temporaries`] (called by the CLI's SIGINT/SIGTERM handler) removes them all and
//!   keeps any new one from being created until the process ends;
//! - temporaries of a process that was killed (SIGKILL, power loss) are removed by the next
//!   write into that folder ([`remove_stale_temporaries`]): only files of our own pattern
//!   `.NAME.tmp-PID` whose process is gone;
//! - [`OutputLock`] keeps two runs from writing into one output folder at the same time.

use std::collections::HashSet;
use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicI32, Ordering};
use std::sync::{Mutex, MutexGuard};

/// Files this process must remove if it is interrupted: its temporaries and its lock files.
static OWNED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Folders already cleaned of stale temporaries by this process.
static CLEANED: Mutex<Option<HashSet<PathBuf>>> = Mutex::new(None);
/// The signal that asked this process to stop (0: none).
static INTERRUPT: AtomicI32 = AtomicI32::new(0);

fn owned() -> MutexGuard<'static, Vec<PathBuf>> {
    OWNED.lock().unwrap_or_else(|e| e.into_inner())
}

fn disown(path: &Path) {
    let mut list = owned();
    if let Some(i) = list.iter().rposition(|p| p == path) {
        list.swap_remove(i);
    }
}

/// Removes every temporary and lock file this process has open, and returns a guard that keeps
/// new ones from being created while it lives: the caller (a signal handler thread) then ends
/// the process, guard held. Returns how many files it removed with the guard.
///
/// ```
/// let (removed, _guard) = copzmp::io::atomic::remove_temporaries();
/// assert_eq!(removed, 0);
/// ```
pub fn remove_temporaries() -> (usize, MutexGuard<'static, Vec<PathBuf>>) {
    let mut list = owned();
    let removed = list
        .drain(..)
        .filter(|p| fs::remove_file(p).is_ok())
        .count();
    (removed, list)
}

/// Records that signal `signal` asked the process to stop: long runs (batches) stop starting new
/// work ([`interrupt_requested`]).
///
/// ```
/// copzmp::io::atomic::request_interrupt(15);
/// assert_eq!(copzmp::io::atomic::interrupt_requested(), Some(15));
/// ```
pub fn request_interrupt(signal: i32) {
    INTERRUPT.store(signal, Ordering::SeqCst);
}

/// The signal that asked the process to stop, if one did ([`request_interrupt`]).
///
/// ```
/// // Nothing asked this doc-test to stop.
/// assert_eq!(copzmp::io::atomic::interrupt_requested(), None);
/// ```
pub fn interrupt_requested() -> Option<i32> {
    match INTERRUPT.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// Whether process `pid` is alive, as far as this system can tell (`/proc`); `None` where there
/// is no `/proc` (nothing is then treated as stale).
fn process_alive(pid: u32) -> Option<bool> {
    if !Path::new("/proc/self").exists() {
        return None;
    }
    Some(Path::new("/proc").join(pid.to_string()).exists())
}

/// The PID of a temporary of our pattern `.NAME.tmp-PID` (or the lock `.copzmp.lock`
/// holding it), else `None`.
fn temporary_pid(file_name: &str) -> Option<u32> {
    let rest = file_name.strip_prefix('.')?;
    let (name, pid) = rest.rsplit_once(".tmp-")?;
    if name.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// Removes from `dir` the temporaries of our own pattern (`.NAME.tmp-PID`) whose process is gone
/// (left by a run that was killed); files of a live process, of this process and of any other
/// name are left alone. Returns the files removed.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("copzmp-doc-stale-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// // PID 4294967295 never exists; ours does.
/// std::fs::write(dir.join(".timeseries.csv.tmp-4294967295"), "x").unwrap();
/// std::fs::write(dir.join(format!(".summary.json.tmp-{}", std::process::id())), "x").unwrap();
/// std::fs::write(dir.join("notes.tmp-1"), "x").unwrap();
/// let removed = copzmp::io::atomic::remove_stale_temporaries(&dir).unwrap();
/// # if std::path::Path::new("/proc/self").exists() {
/// assert_eq!(removed, vec![dir.join(".timeseries.csv.tmp-4294967295")]);
/// # }
/// assert!(dir.join("notes.tmp-1").exists());
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn remove_stale_temporaries(dir: &Path) -> io::Result<Vec<PathBuf>> {
    let me = std::process::id();
    let mut removed = Vec::new();
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temporary_pid) else {
            continue;
        };
        if pid == me || process_alive(pid) != Some(false) || !entry.file_type()?.is_file() {
            continue;
        }
        let path = entry.path();
        if fs::remove_file(&path).is_ok() {
            removed.push(path);
        }
    }
    Ok(removed)
}

/// [`remove_stale_temporaries`] once per folder and process (errors ignored: cleaning is a
/// courtesy, the write itself reports real problems).
fn clean_once(dir: &Path) {
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let mut cleaned = CLEANED.lock().unwrap_or_else(|e| e.into_inner());
    if cleaned
        .get_or_insert_with(HashSet::new)
        .insert(dir.to_path_buf())
    {
        let _ = remove_stale_temporaries(dir);
    }
}

/// Exclusive use of an output folder by one run: the file `.copzmp.lock` (holding the PID) is
/// created in it, and a second run finds it and fails with a message naming the holder. A lock
/// left by a process that is gone is taken over. Removed when dropped, and by
/// [`remove_temporaries`] on a signal.
///
/// ```
/// use copzmp::io::atomic::OutputLock;
/// let dir = std::env::temp_dir().join(format!("copzmp-doc-lock-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let lock = OutputLock::acquire(&dir).unwrap();
/// let second = OutputLock::acquire(&dir).unwrap_err().to_string();
/// assert!(second.contains("in use by another copzmp run"), "{second}");
/// drop(lock);
/// assert!(OutputLock::acquire(&dir).is_ok());
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
#[derive(Debug)]
pub struct OutputLock {
    path: PathBuf,
}

/// The lock file's name in an output folder.
pub const LOCK_FILE: &str = ".copzmp.lock";

impl OutputLock {
    /// Takes the lock of folder `dir` (which must exist). The error (kind `WouldBlock` when
    /// another live run holds it) names the folder, the holder's PID and the lock file.
    pub fn acquire(dir: &Path) -> io::Result<Self> {
        let path = dir.join(LOCK_FILE);
        for _ in 0..3 {
            let mut list = owned();
            match fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    list.push(path.clone());
                    drop(list);
                    writeln!(f, "{}", std::process::id())?;
                    return Ok(Self { path });
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {
                    drop(list);
                    let text = fs::read_to_string(&path).unwrap_or_default();
                    let holder = text.trim().parse::<u32>().ok();
                    let alive = holder.map(process_alive);
                    // A lock being written (no PID yet) or of a live process: in use.
                    if alive == Some(Some(false)) {
                        let _ = fs::remove_file(&path); // the holder was killed: take over
                        continue;
                    }
                    return Err(io::Error::new(
                        io::ErrorKind::WouldBlock,
                        format!(
                            "output folder {} is in use by another copzmp run (PID {}; lock file {}): wait for it to finish or choose another output folder",
                            dir.display(),
                            holder.map_or("unknown".into(), |p| p.to_string()),
                            path.display()
                        ),
                    ));
                }
                Err(e) => return Err(e),
            }
        }
        Err(io::Error::other(format!(
            "could not take the lock {} (it keeps reappearing)",
            path.display()
        )))
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        disown(&self.path);
    }
}

/// Writes `path` atomically: `write` fills a buffered temporary file next to it, which is synced
/// and renamed to `path` only if `write` succeeds. On error the temporary file is removed and
/// any previous `path` is left untouched.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("copzmp-doc-atomic-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let path = dir.join("out.txt");
/// copzmp::io::atomic::write_atomically(&path, |w| { use std::io::Write; writeln!(w, "hello") }).unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello\n");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn write_atomically<F>(path: &Path, write: F) -> io::Result<()>
where
    F: FnOnce(&mut BufWriter<File>) -> io::Result<()>,
{
    let tmp = temporary_sibling(path);
    clean_once(path.parent().unwrap_or(Path::new(".")));
    let result = (|| {
        let file = {
            // Registered before it exists, under the lock that an interrupt holds to the end.
            let mut list = owned();
            let file = File::create(&tmp)?;
            list.push(tmp.clone());
            file
        };
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    disown(&tmp);
    result
}

/// Writes `bytes` to `path` atomically (see [`write_atomically`]).
///
/// ```
/// let path = std::env::temp_dir().join(format!("copzmp-doc-bytes-{}.bin", std::process::id()));
/// copzmp::io::atomic::write_bytes_atomically(&path, b"abc").unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"abc");
/// # std::fs::remove_file(&path).unwrap();
/// ```
pub fn write_bytes_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomically(path, |w| w.write_all(bytes))
}

fn temporary_sibling(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}
