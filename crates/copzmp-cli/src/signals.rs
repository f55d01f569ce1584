//! SIGINT and SIGTERM: nothing of an interrupted run is left behind.
//!
//! A thread waits for the signals (signal-hook's iterator: the handler itself only writes to a
//! pipe). On a signal it removes the run's temporaries and lock files
//! (`copzmp::io::atomic::remove_temporaries`, which also keeps new ones from being created) and
//! ends the process by the same signal, default action — so the exit status stays what the
//! shell expects, 130 for SIGINT and 143 for SIGTERM, and the previous outputs stay intact.
//! A batch run ([`defer_first_signal`]) instead stops starting trials on the first signal, lets
//! the running ones finish, writes `summaries.csv` and then ends by that signal
//! ([`end_if_interrupted`]); a second signal ends it at once.

use std::sync::atomic::{AtomicBool, Ordering};

use copzmp::io::atomic::{interrupt_requested, remove_temporaries, request_interrupt};

static DEFER: AtomicBool = AtomicBool::new(false);

/// Installs the handler thread (once, at start-up).
pub fn install() -> anyhow::Result<()> {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM])?;
        std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || {
                for signal in signals.forever() {
                    if DEFER.load(Ordering::SeqCst) && interrupt_requested().is_none() {
                        request_interrupt(signal);
                        eprintln!(
                            "copzmp: {} received: no new trial is started; the running ones finish and summaries.csv is written (send it again to stop at once)",
                            name(signal)
                        );
                        continue;
                    }
                    end_by(signal);
                }
            })?;
    }
    Ok(())
}

/// From now on the first signal only asks the run to stop starting new work
/// (`copzmp::io::atomic::interrupt_requested`).
pub fn defer_first_signal() {
    DEFER.store(true, Ordering::SeqCst);
}

/// After a deferred signal: removes what is left and ends the process by that signal.
pub fn end_if_interrupted() {
    if let Some(signal) = interrupt_requested() {
        end_by(signal);
    }
}

#[cfg(unix)]
fn name(signal: i32) -> &'static str {
    signal_hook::low_level::signal_name(signal).unwrap_or("signal")
}

/// Removes the temporaries (holding the guard so that no new one appears) and dies by `signal`.
fn end_by(signal: i32) -> ! {
    let (_removed, _guard) = remove_temporaries();
    #[cfg(unix)]
    {
        let _ = signal_hook::low_level::emulate_default_handler(signal);
    }
    std::process::exit(128 + signal)
}
