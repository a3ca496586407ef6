//! Running a renderer as a child process with a time limit, so that a hang or a crash of
//! one scene is a status of that scene and not the end of the suite.

use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How a child process ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Exit {
    /// It exited with this status code.
    Code(i32),
    /// A signal ended it (a crash such as SIGSEGV or SIGABRT).
    Signal(i32),
    /// It ran longer than the limit and was killed.
    TimedOut,
    /// It could not be started; the system's reason.
    NotStarted(String),
}

impl Exit {
    /// True for exit status 0.
    pub fn success(&self) -> bool {
        *self == Exit::Code(0)
    }

    fn from_status(status: ExitStatus) -> Exit {
        if let Some(code) = status.code() {
            return Exit::Code(code);
        }
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            if let Some(signal) = status.signal() {
                return Exit::Signal(signal);
            }
        }
        Exit::Code(-1)
    }
}

/// What running a child process gave.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// How it ended.
    pub exit: Exit,
    /// Wall-clock time from start to end (or to the kill).
    pub wall: Duration,
    /// Everything it wrote on standard output and standard error, in that order (read
    /// from files, so a chatty child cannot block on a full pipe).
    pub output: String,
}

/// Runs `cmd` with standard output and error sent to files in `scratch` (which must
/// exist) and standard input closed, killing it once it has run for `limit`.
pub fn run(cmd: &mut Command, limit: Duration, scratch: &Path) -> Outcome {
    let out_path = scratch.join("stdout.txt");
    let err_path = scratch.join("stderr.txt");
    let files =
        std::fs::File::create(&out_path).and_then(|o| Ok((o, std::fs::File::create(&err_path)?)));
    let (out, err) = match files {
        Ok(f) => f,
        Err(e) => {
            return Outcome {
                exit: Exit::NotStarted(format!("cannot create {}: {e}", scratch.display())),
                wall: Duration::ZERO,
                output: String::new(),
            };
        }
    };
    let start = Instant::now();
    let mut child = match cmd
        .stdin(Stdio::null())
        .stdout(Stdio::from(out))
        .stderr(Stdio::from(err))
        .spawn()
    {
        Ok(c) => c,
        Err(e) => {
            return Outcome {
                exit: Exit::NotStarted(e.to_string()),
                wall: start.elapsed(),
                output: String::new(),
            };
        }
    };
    // Poll quickly at first (most renders of the suite take well under a second), then
    // every 20 ms.
    let mut pause = Duration::from_millis(1);
    let exit = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Exit::from_status(status),
            Ok(None) => {}
            Err(e) => break Exit::NotStarted(format!("cannot wait for the process: {e}")),
        }
        if start.elapsed() >= limit {
            let _ = child.kill();
            let _ = child.wait();
            break Exit::TimedOut;
        }
        std::thread::sleep(pause);
        pause = (pause * 2).min(Duration::from_millis(20));
    };
    let wall = start.elapsed();
    let read = |p: &Path| {
        std::fs::read(p)
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .unwrap_or_default()
    };
    let mut output = read(&out_path);
    output.push_str(&read(&err_path));
    Outcome { exit, wall, output }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("povrs-process-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[cfg(unix)]
    #[test]
    fn exit_codes_output_and_timeouts() {
        let d = scratch("a");
        let o = run(
            Command::new("sh").args(["-c", "echo out; echo err >&2; exit 3"]),
            Duration::from_secs(20),
            &d,
        );
        assert_eq!(o.exit, Exit::Code(3));
        assert_eq!(o.output, "out\nerr\n");

        let start = Instant::now();
        let o = run(
            Command::new("sleep").arg("30"),
            Duration::from_millis(200),
            &d,
        );
        assert_eq!(o.exit, Exit::TimedOut);
        assert!(start.elapsed() < Duration::from_secs(10), "killed promptly");
        assert!(o.wall >= Duration::from_millis(200));

        let o = run(
            Command::new("sh").args(["-c", "kill -SEGV $$"]),
            Duration::from_secs(20),
            &d,
        );
        assert_eq!(o.exit, Exit::Signal(11));
        assert!(!o.exit.success());

        let o = run(
            &mut Command::new("/no/such/program"),
            Duration::from_secs(1),
            &d,
        );
        assert!(matches!(o.exit, Exit::NotStarted(_)), "{:?}", o.exit);
        assert!(
            run(&mut Command::new("true"), Duration::from_secs(20), &d)
                .exit
                .success()
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}
