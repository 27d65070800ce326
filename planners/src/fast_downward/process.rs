//! Running an external planner as a child process, safely.
//!
//! Fast Downward's driver is a Python script that starts two more processes
//! (the translator, then the search). Killing only the driver would leave
//! them running, so the child is started as the leader of a process group of
//! its own (`process_group(0)`), and every kill is sent to the whole group
//! with `killpg`. The driver's own limits are CPU-time limits, which a loaded
//! machine reaches long after the wall-clock limit the user asked for, so
//! this module enforces the wall-clock deadline itself.
//!
//! Invariants:
//! - when [`run`] returns, the child has been reaped; if it was killed, the
//!   kill went to its whole process group first, so no descendant outlives
//!   the call;
//! - stdout and stderr are drained by reader threads while the child runs,
//!   so a chatty child never blocks on a full pipe;
//! - cancellation and the deadline are noticed within [`POLL`];
//! - the child is reaped with `wait4`, never through `std::process::Child`,
//!   so that its peak memory can be read from the kernel.

use std::io::{BufRead, BufReader, Read};
use std::os::unix::process::CommandExt;
use std::process::{ChildStderr, ChildStdout, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread;
use std::time::{Duration, Instant};

/// How often, at most, a running child is checked for having ended, for the
/// deadline and for cancellation; this bounds how late a kill can be.
pub(super) const POLL: Duration = Duration::from_millis(20);

/// How a child process ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    /// It exited by itself with this code.
    Exited(i32),
    /// It was killed by a signal it was not sent by us.
    Signalled(i32),
    /// We killed it at the deadline.
    TimedOut,
    /// We killed it because the cancel flag was set.
    Cancelled,
}

/// The result of [`run`].
#[derive(Clone, Debug)]
pub(super) struct Finished {
    pub ending: Ending,
    pub stdout: String,
    pub stderr: String,
    /// Wall-clock time from spawn to reaping.
    pub wall: Duration,
    /// The process id of the child, which was also its process group id.
    pub pgid: i32,
    /// The peak resident memory of the child and its descendants, in KiB.
    pub max_rss_kb: Option<u64>,
}

/// A callback for each line of the child's stdout.
pub(super) type LineFn = Arc<dyn Fn(&str) + Send + Sync>;

/// When and how to stop a child early.
#[derive(Clone, Default)]
pub(super) struct Watch {
    pub deadline: Option<Instant>,
    pub cancel: Option<Arc<AtomicBool>>,
    /// Called with each stdout line as it arrives (from a reader thread).
    pub on_line: Option<LineFn>,
}

/// Runs `command` to completion in a process group of its own, killing the
/// group at the deadline or on cancellation. Stdin is closed.
pub(super) fn run(mut command: Command, watch: &Watch) -> std::io::Result<Finished> {
    command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .process_group(0);
    let start = Instant::now();
    let mut child = command.spawn()?;
    // The id of a process we spawned always fits: Linux pids are < 2^22.
    let pgid = child.id() as i32;

    let out_reader = read_lines(child.stdout.take(), watch.on_line.clone());
    let err_reader = read_all(child.stderr.take());
    let (ending, max_rss_kb) = match wait_for(pgid, watch) {
        Ok(ended) => ended,
        Err(e) => {
            let _ = child.wait();
            return Err(e);
        }
    };
    // The readers end when every holder of the pipes' write ends is gone:
    // the child, and after a group kill its descendants too.
    let stdout = out_reader.join().unwrap_or_default();
    let stderr = err_reader.join().unwrap_or_default();
    Ok(Finished {
        ending,
        stdout,
        stderr,
        wall: start.elapsed(),
        pgid,
        max_rss_kb,
    })
}

/// Reads `stdout` line by line on a thread, passing each line to
/// `on_line`; the thread returns the whole text.
fn read_lines(stdout: Option<ChildStdout>, on_line: Option<LineFn>) -> thread::JoinHandle<String> {
    thread::spawn(move || {
        let mut text = String::new();
        if let Some(out) = stdout {
            let mut reader = BufReader::new(out);
            let mut line = Vec::new();
            while let Ok(n) = reader.read_until(b'\n', &mut line) {
                if n == 0 {
                    break;
                }
                let s = String::from_utf8_lossy(&line);
                if let Some(f) = &on_line {
                    f(s.trim_end());
                }
                text.push_str(&s);
                line.clear();
            }
        }
        text
    })
}

/// Reads `stderr` to its end on a thread.
fn read_all(stderr: Option<ChildStderr>) -> thread::JoinHandle<String> {
    thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut err) = stderr {
            let _ = err.read_to_end(&mut bytes);
        }
        String::from_utf8_lossy(&bytes).into_owned()
    })
}

/// Waits for the process group `pgid` to end, killing it when `watch`
/// is cancelled or its deadline passes; how it ended and its peak memory.
/// The group is killed on an error too.
fn wait_for(pgid: i32, watch: &Watch) -> std::io::Result<(Ending, Option<u64>)> {
    let mut pause = Duration::from_micros(200);
    loop {
        match reap(pgid) {
            Ok(Some(ended)) => return Ok(ended),
            Ok(None) => {}
            Err(e) => {
                kill_group(pgid);
                return Err(e);
            }
        }
        let cancelled = watch
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed));
        let expired = watch.deadline.is_some_and(|d| Instant::now() >= d);
        if cancelled || expired {
            kill_group(pgid);
            let rss = reap_blocking(pgid);
            let ending = if cancelled {
                Ending::Cancelled
            } else {
                Ending::TimedOut
            };
            return Ok((ending, rss));
        }
        // Short pauses first, so that quick runs are not charged for the
        // polling; a long run is checked every POLL.
        thread::sleep(pause);
        pause = (pause * 2).min(POLL);
    }
}

/// Reaps the child `pid` if it has ended, with its resource usage.
///
/// `wait4` is used instead of `Child::wait` for the usage: on Linux its
/// `ru_maxrss` is the largest resident set of the child and of every
/// descendant it waited for, i.e. the peak of the driver, the translator and
/// the search, comparable to the native planner's own peak.
fn reap(pid: i32) -> std::io::Result<Option<(Ending, Option<u64>)>> {
    let mut status = 0;
    // SAFETY: an all-zero rusage is a valid value of this plain C struct.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: the pointers are to live locals; `pid` is our own child.
    let r = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut usage) };
    match r {
        0 => Ok(None),
        r if r == pid => {
            let ending = if libc::WIFEXITED(status) {
                Ending::Exited(libc::WEXITSTATUS(status))
            } else if libc::WIFSIGNALED(status) {
                Ending::Signalled(libc::WTERMSIG(status))
            } else {
                // Stopped or continued children are not reported without
                // WUNTRACED/WCONTINUED; treat anything else as a crash.
                Ending::Signalled(0)
            };
            let rss = u64::try_from(usage.ru_maxrss).ok().filter(|&kb| kb > 0);
            Ok(Some((ending, rss)))
        }
        _ => {
            let e = std::io::Error::last_os_error();
            if e.kind() == std::io::ErrorKind::Interrupted {
                Ok(None)
            } else {
                Err(e)
            }
        }
    }
}

/// Reaps a child that was just killed.
fn reap_blocking(pid: i32) -> Option<u64> {
    loop {
        match reap(pid) {
            Ok(Some((_, rss))) => return rss,
            Ok(None) => thread::sleep(Duration::from_millis(1)),
            Err(_) => return None,
        }
    }
}

/// Sends SIGKILL to every process of the group `pgid`. A group that no
/// longer exists is not an error.
fn kill_group(pgid: i32) {
    // SAFETY: killpg has no memory-safety preconditions; a stale group id
    // only yields ESRCH.
    unsafe {
        libc::killpg(pgid, libc::SIGKILL);
    }
}

/// The ids of the live (non-zombie) processes in process group `pgid`, read
/// from `/proc`. Used by tests to check that no process outlives a call.
pub fn live_group_members(pgid: i32) -> Vec<i32> {
    let Ok(entries) = std::fs::read_dir("/proc") else {
        return Vec::new();
    };
    let mut pids = Vec::new();
    for entry in entries.flatten() {
        let Ok(pid) = entry.file_name().to_string_lossy().parse::<i32>() else {
            continue;
        };
        let Ok(stat) = std::fs::read_to_string(entry.path().join("stat")) else {
            continue;
        };
        // `pid (comm) state ppid pgrp ...`; comm may contain spaces and
        // parentheses, so split after the last `)`.
        let Some(close) = stat.rfind(')') else {
            continue;
        };
        let fields: Vec<&str> = stat[close + 1..].split_whitespace().collect();
        if fields.len() > 2 && fields[0] != "Z" && fields[0] != "X" && fields[2] == pgid.to_string()
        {
            pids.push(pid);
        }
    }
    pids
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sh(script: &str) -> Command {
        let mut c = Command::new("sh");
        c.arg("-c").arg(script);
        c
    }

    /// Waits (boundedly) for the kernel and init to dispose of killed
    /// processes; returns the members still alive afterwards.
    fn survivors(pgid: i32) -> Vec<i32> {
        for _ in 0..100 {
            let live = live_group_members(pgid);
            if live.is_empty() {
                return live;
            }
            thread::sleep(Duration::from_millis(20));
        }
        live_group_members(pgid)
    }

    #[test]
    fn exit_code_and_output_are_captured() {
        let f = run(sh("echo out; echo err >&2; exit 7"), &Watch::default()).unwrap();
        assert_eq!(f.ending, Ending::Exited(7));
        assert_eq!(f.stdout, "out\n");
        assert_eq!(f.stderr, "err\n");
    }

    #[test]
    fn deadline_kills_the_whole_group() {
        // The shell starts two grandchildren that would outlive it if only
        // the shell were killed.
        let watch = Watch {
            deadline: Some(Instant::now() + Duration::from_millis(200)),
            ..Watch::default()
        };
        let f = run(sh("sleep 30 & sleep 30 & wait"), &watch).unwrap();
        assert_eq!(f.ending, Ending::TimedOut);
        assert_eq!(survivors(f.pgid), Vec::<i32>::new());
    }

    #[test]
    fn cancel_flag_kills_the_whole_group() {
        let cancel = Arc::new(AtomicBool::new(false));
        let setter = {
            let cancel = cancel.clone();
            thread::spawn(move || {
                thread::sleep(Duration::from_millis(100));
                cancel.store(true, Ordering::Relaxed);
            })
        };
        let watch = Watch {
            cancel: Some(cancel),
            ..Watch::default()
        };
        let f = run(sh("sleep 30 & sleep 30; wait"), &watch).unwrap();
        setter.join().unwrap();
        assert_eq!(f.ending, Ending::Cancelled);
        assert_eq!(survivors(f.pgid), Vec::<i32>::new());
    }

    #[test]
    fn lines_are_reported_as_they_arrive() {
        let seen = Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
        let sink = seen.clone();
        let watch = Watch {
            on_line: Some(Arc::new(move |l: &str| {
                sink.lock().unwrap().push(l.to_string())
            })),
            ..Watch::default()
        };
        let f = run(sh("echo a; echo b"), &watch).unwrap();
        assert_eq!(f.ending, Ending::Exited(0));
        assert_eq!(
            *seen.lock().unwrap(),
            vec!["a".to_string(), "b".to_string()]
        );
    }

    #[test]
    fn peak_memory_covers_descendants() {
        // `sort` holds its one 64 MiB line in memory; it is a child of the
        // shell we start, which waits for it.
        let f = run(
            sh("head -c 67108864 /dev/zero | sort >/dev/null; true"),
            &Watch::default(),
        )
        .unwrap();
        assert_eq!(f.ending, Ending::Exited(0));
        let kb = f.max_rss_kb.unwrap();
        assert!(kb >= 64 * 1024, "{kb} KiB");
    }

    #[test]
    fn a_signal_we_did_not_send_is_reported() {
        let f = run(sh("kill -9 $$"), &Watch::default()).unwrap();
        assert_eq!(f.ending, Ending::Signalled(9));
    }
}
