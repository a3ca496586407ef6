//! POV-Ray's shell-out commands: `Pre_Scene_Command`, `Pre_Frame_Command`,
//! `Post_Frame_Command`, `Post_Scene_Command`, `User_Abort_Command`,
//! `Fatal_Error_Command` and their `*_Return` actions, run only where `povray.conf`'s
//! `[Shellout Security]` (or `povrs render --allow-shellout`) allows them.
//!
//! As POV-Ray 3.7 runs them (`frontend/shelloutprocessing.cpp`, `vfe/unix/vfeplatform.cpp`):
//! - The command is the text up to the first blank outside quotes (quotes around it are
//!   removed, a backslash escapes the next character); the rest are its parameters, in
//!   which `%o` is the output file, `%s` the scene's file name, `%n` the frame number,
//!   `%k` the clock (six decimals), `%w` and `%h` the image size; any other `%x` stays.
//!   Command and parameters go to `/bin/sh -c`, as POV-Ray's `system()` call does; a
//!   command ending in `&` (run in the background) is refused.
//! - The events: pre-scene before the first frame, pre-frame and post-frame around each
//!   frame, post-scene after the last; fatal-error when the render fails.
//! - A `*_Return` value is one letter, optionally after `-` or `!` (which reverses what
//!   counts as failure): `i` ignore, `s` skip, `a` skip all, `q` quit, `u` user abort,
//!   `f` fatal error. The action applies when the command fails (a non-zero exit, or a
//!   command that was not allowed to run: POV-Ray counts that as an exit of 1). Skip
//!   after pre-scene skips every frame (with `a`, post-scene does not run either); after
//!   pre-frame `s` skips that frame and `a` all the remaining ones; after post-frame
//!   either skips the remaining frames. Quit stops at once with success, user abort and
//!   fatal error stop with a failure, after running their own commands.
//!
//! Where POV-Ray 3.7.0.10 on Unix and its documentation disagree, povrs follows the
//! documentation: POV-Ray's Unix build counts every command as failed whatever its exit
//! status (so any `*_Return` action other than ignore always fires), and passes `%%`
//! through as two percent signs; povrs uses the exit status and writes `%%` as one `%`.

use std::process::Command;

/// When a shell-out runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event {
    /// Before the first frame (`Pre_Scene_Command`).
    PreScene,
    /// Before each frame (`Pre_Frame_Command`).
    PreFrame,
    /// After each frame (`Post_Frame_Command`).
    PostFrame,
    /// After the last frame (`Post_Scene_Command`).
    PostScene,
    /// When the render is stopped by the user or a shell-out (`User_Abort_Command`).
    UserAbort,
    /// When the render fails (`Fatal_Error_Command`).
    FatalError,
}

impl Event {
    /// Every event, in the order of [`Shellouts::commands`].
    pub const ALL: [Event; 6] = [
        Event::PreScene,
        Event::PreFrame,
        Event::PostFrame,
        Event::PostScene,
        Event::UserAbort,
        Event::FatalError,
    ];

    /// The INI key of the command (`Pre_Scene_Command`).
    pub fn key(self) -> &'static str {
        match self {
            Event::PreScene => "Pre_Scene_Command",
            Event::PreFrame => "Pre_Frame_Command",
            Event::PostFrame => "Post_Frame_Command",
            Event::PostScene => "Post_Scene_Command",
            Event::UserAbort => "User_Abort_Command",
            Event::FatalError => "Fatal_Error_Command",
        }
    }

    /// The event of an INI key, `Pre_Scene_Command` or `Pre_Scene_Return` (any case),
    /// and whether it is the return key.
    pub fn of_key(key: &str) -> Option<(Event, bool)> {
        let lower = key.to_ascii_lowercase();
        let (stem, ret) = if let Some(s) = lower.strip_suffix("_command") {
            (s.to_string(), false)
        } else if let Some(s) = lower.strip_suffix("_return") {
            (s.to_string(), true)
        } else {
            return None;
        };
        Event::ALL
            .into_iter()
            .find(|e| e.key().to_ascii_lowercase().strip_suffix("_command") == Some(&stem))
            .map(|e| (e, ret))
    }

    /// The event's place in [`Event::ALL`] and [`Shellouts::commands`].
    fn index(self) -> usize {
        self as usize
    }

    fn phase(self) -> &'static str {
        match self {
            Event::PreScene => "pre-scene",
            Event::PreFrame => "pre-frame",
            Event::PostFrame => "post-frame",
            Event::PostScene => "post-scene",
            Event::UserAbort => "user abort",
            Event::FatalError => "fatal error",
        }
    }
}

/// What a failed command asks for (`*_Return`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Action {
    /// `i`: nothing (the default).
    #[default]
    Ignore,
    /// `s`: skip (the frame, or the remaining frames).
    Skip,
    /// `a`: skip all remaining frames.
    SkipAll,
    /// `q`: stop, successfully.
    Quit,
    /// `u`: stop as a user abort.
    Abort,
    /// `f`: stop as a fatal error.
    Fatal,
}

/// One event's command and return action.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Shellout {
    /// The command line as written, before `%` substitution.
    pub command: String,
    /// What a failure asks for.
    pub action: Action,
    /// `-` or `!` before the action: success and failure swap.
    pub negate: bool,
    /// Where the command was set (`file.ini:4`), for messages.
    pub place: Option<String>,
}

/// The commands of every event, as the INI keys set them.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Shellouts {
    /// Indexed as [`Event::ALL`]; `None` (or an empty command) when unset.
    pub commands: [Option<Shellout>; 6],
}

/// What a frame's run of the events leads to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// Go on.
    Continue,
    /// Skip this frame (pre-frame `s`).
    SkipFrame,
    /// Render no more frames; `post_scene` says whether post-scene still runs.
    SkipRest {
        /// Whether the post-scene command still runs.
        post_scene: bool,
    },
    /// Stop now, successfully, with no more shell-outs (`q`).
    Quit,
    /// Stop with a failure (`u` or `f`), after that event's command; the message says why.
    Fail(String),
}

impl Outcome {
    /// Whether the run stops here (quit or failure), with [`Outcome::result`].
    pub fn ends_run(&self) -> bool {
        matches!(self, Outcome::Quit | Outcome::Fail(_))
    }

    /// The run's result when it stops here: success for a quit, the message of a failure.
    pub fn result(self) -> Result<(), String> {
        match self {
            Outcome::Fail(m) => Err(m),
            _ => Ok(()),
        }
    }
}

/// The values `%` substitutes.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    /// `%s`: the scene's file name.
    pub scene: String,
    /// `%o`: the output file.
    pub output: String,
    /// `%w`.
    pub width: u32,
    /// `%h`.
    pub height: u32,
    /// `%k`.
    pub clock: f64,
    /// `%n`.
    pub frame: i64,
}

impl Shellouts {
    /// Sets `key` (a `*_Command` or `*_Return` key) to `value`; false when the key is
    /// not one of them.
    pub fn set(&mut self, key: &str, value: &str, place: Option<&str>) -> bool {
        let Some((event, ret)) = Event::of_key(key) else {
            return false;
        };
        let slot = self.commands[event.index()].get_or_insert_with(Shellout::default);
        if ret {
            let mut chars = value.trim().chars();
            let mut c = chars.next();
            if matches!(c, Some('-' | '!')) {
                slot.negate = true;
                c = chars.next();
            } else {
                slot.negate = false;
            }
            slot.action = match c.map(|c| c.to_ascii_lowercase()) {
                Some('s') => Action::Skip,
                Some('a') => Action::SkipAll,
                Some('q') => Action::Quit,
                Some('u') => Action::Abort,
                Some('f') => Action::Fatal,
                _ => Action::Ignore,
            };
        } else {
            slot.command = value.to_string();
            slot.place = place.map(str::to_string);
        }
        true
    }

    /// Whether any command is set.
    pub fn any(&self) -> bool {
        self.commands
            .iter()
            .flatten()
            .any(|c| !c.command.trim().is_empty())
    }

    /// The keys of the commands set, for messages.
    pub fn keys(&self) -> Vec<&'static str> {
        Event::ALL
            .into_iter()
            .filter(|e| {
                self.commands[e.index()]
                    .as_ref()
                    .is_some_and(|c| !c.command.trim().is_empty())
            })
            .map(Event::key)
            .collect()
    }

    /// Runs `event`'s command, if one is set, and says what its result asks for.
    /// `allowed` is the `[Shellout Security]` rule; a command it forbids is not run, and
    /// `warn` is told so, naming the key.
    pub fn run(
        &self,
        event: Event,
        v: &Values,
        allowed: bool,
        warn: &mut dyn FnMut(String),
    ) -> Outcome {
        let Some(sh) = &self.commands[event.index()] else {
            return Outcome::Continue;
        };
        let Some((command, params)) = split_command(&sh.command) else {
            return Outcome::Continue;
        };
        let params = expand(&params, v);
        let line = if params.is_empty() {
            command.clone()
        } else {
            format!("{command} {params}")
        };
        let status = if !allowed {
            warn(format!(
                "{}`{}`: shell-outs are forbidden ([Shellout Security] of povray.conf); `{command}` was not run (allow with --allow-shellout, or `allowed` in povray.conf)",
                sh.place
                    .as_ref()
                    .map_or(String::new(), |p| format!("{p}: ")),
                event.key()
            ));
            1
        } else if line.trim_end().ends_with('&') {
            warn(format!(
                "`{}`: a command run in the background (`&`) is refused, as POV-Ray refuses it",
                event.key()
            ));
            1
        } else {
            match Command::new("/bin/sh").arg("-c").arg(&line).status() {
                Ok(s) => s.code().unwrap_or(-1),
                Err(e) => {
                    warn(format!("`{}`: cannot run `{command}`: {e}", event.key()));
                    -1
                }
            }
        };
        let failed = (status != 0) != sh.negate;
        if !failed {
            return Outcome::Continue;
        }
        let why = |what: &str| {
            format!(
                "the {} shell-out (`{command}`, exit status {status}) asked povrs to {what}",
                event.phase()
            )
        };
        match (event, sh.action) {
            (_, Action::Ignore) => Outcome::Continue,
            (Event::UserAbort | Event::FatalError, _) => Outcome::Continue,
            (_, Action::Quit) => {
                warn(why("quit"));
                Outcome::Quit
            }
            (_, Action::Abort) => {
                let m = why("stop as a user abort");
                self.run(Event::UserAbort, v, allowed, warn);
                Outcome::Fail(m)
            }
            (_, Action::Fatal) => {
                let m = why("stop with a fatal error");
                self.run(Event::FatalError, v, allowed, warn);
                Outcome::Fail(m)
            }
            (Event::PreScene, a) => {
                warn(why("skip all frames"));
                Outcome::SkipRest {
                    post_scene: a != Action::SkipAll,
                }
            }
            (Event::PreFrame, Action::Skip) => {
                warn(why(&format!("skip frame {}", v.frame)));
                Outcome::SkipFrame
            }
            (Event::PreFrame | Event::PostFrame, _) => {
                warn(why("skip all remaining frames"));
                Outcome::SkipRest { post_scene: true }
            }
            (Event::PostScene, _) => Outcome::Continue,
        }
    }
}

/// The command and its parameters: the command up to the first blank outside quotes,
/// backslashes escaping the next character and quotes around it removed; `None` when
/// empty.
pub fn split_command(raw: &str) -> Option<(String, String)> {
    let text = raw.trim();
    let (mut in_single, mut in_double, mut escaped) = (false, false, false);
    let mut command = String::new();
    let mut end = text.len();
    for (i, c) in text.char_indices() {
        if escaped {
            escaped = false;
            command.push(c);
        } else if c == '\\' {
            escaped = true;
        } else {
            match c {
                '"' => in_double = !in_double,
                '\'' => in_single = !in_single,
                c if c.is_whitespace() && !in_single && !in_double => {
                    end = i;
                    break;
                }
                _ => {}
            }
            command.push(c);
        }
    }
    let mut command = command.trim().to_string();
    if command.len() > 1 {
        let (first, last) = (command.as_bytes()[0], command.as_bytes()[command.len() - 1]);
        if (first == b'\'' || first == b'"') && first == last {
            command = command[1..command.len() - 1].trim().to_string();
        }
    }
    (!command.is_empty()).then(|| (command, text[end..].trim().to_string()))
}

/// The parameters with POV-Ray's `%` codes replaced.
pub fn expand(params: &str, v: &Values) -> String {
    let mut out = String::new();
    let mut chars = params.chars();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('%') => out.push('%'),
            Some('o') => out.push_str(&v.output),
            Some('s') => out.push_str(&v.scene),
            Some('n') => out.push_str(&v.frame.to_string()),
            // POV-Ray keeps the clock in single precision for this.
            Some('k') => out.push_str(&format!("{:.6}", v.clock as f32)),
            Some('h') => out.push_str(&v.height.to_string()),
            Some('w') => out.push_str(&v.width.to_string()),
            Some(other) => {
                out.push('%');
                out.push(other);
            }
            None => out.push('%'),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values() -> Values {
        Values {
            scene: "a.pov".into(),
            output: "a01.png".into(),
            width: 16,
            height: 12,
            clock: 0.25,
            frame: 3,
        }
    }

    #[test]
    fn commands_split_and_expand_as_pov_ray() {
        assert_eq!(
            split_command("  echo \"pre %n\" >> log "),
            Some(("echo".into(), "\"pre %n\" >> log".into()))
        );
        assert_eq!(
            split_command("'my tool' -x"),
            Some(("my tool".into(), "-x".into()))
        );
        assert_eq!(
            split_command("my\\ tool -x"),
            Some(("my tool".into(), "-x".into()))
        );
        assert_eq!(split_command("   "), None);
        assert_eq!(
            expand("o=%o s=%s n=%n k=%k w=%w h=%h pct=%% x=%x", &values()),
            "o=a01.png s=a.pov n=3 k=0.250000 w=16 h=12 pct=% x=%x"
        );
    }

    #[test]
    fn return_keys_read_letters_and_negation() {
        let mut s = Shellouts::default();
        assert!(s.set("Post_Frame_Return", "!s", None));
        assert!(s.set("post_frame_command", "true", None));
        assert!(!s.set("Width", "3", None));
        let sh = s.commands[Event::PostFrame.index()].clone().unwrap();
        assert_eq!(
            (sh.action, sh.negate, sh.command.as_str()),
            (Action::Skip, true, "true")
        );
        assert_eq!(s.keys(), ["Post_Frame_Command"]);
    }

    #[test]
    fn results_lead_to_pov_rays_actions() {
        let warnings = std::cell::RefCell::new(Vec::new());
        let mut warn = |w: String| warnings.borrow_mut().push(w);
        let mut s = Shellouts::default();
        s.set("Pre_Frame_Command", "exit 3", None);
        s.set("Pre_Frame_Return", "s", None);
        s.set("Post_Frame_Command", "exit 0", None);
        s.set("Post_Frame_Return", "a", None);
        s.set("Pre_Scene_Command", "exit 1", None);
        s.set("Pre_Scene_Return", "q", None);
        let v = values();
        assert_eq!(
            s.run(Event::PreFrame, &v, true, &mut warn),
            Outcome::SkipFrame
        );
        assert_eq!(
            s.run(Event::PostFrame, &v, true, &mut warn),
            Outcome::Continue
        );
        assert_eq!(s.run(Event::PreScene, &v, true, &mut warn), Outcome::Quit);
        // Forbidden: not run, counted as a failure (exit 1), the key named.
        assert_eq!(
            s.run(Event::PreFrame, &v, false, &mut warn),
            Outcome::SkipFrame
        );
        assert!(
            warnings
                .borrow()
                .iter()
                .any(|w| w.contains("`Pre_Frame_Command`: shell-outs are forbidden"))
        );
        // Negated: a failing command succeeds.
        s.set("Post_Frame_Command", "exit 2", None);
        s.set("Post_Frame_Return", "-a", None);
        assert_eq!(
            s.run(Event::PostFrame, &v, true, &mut warn),
            Outcome::Continue
        );
        s.set("Post_Frame_Return", "f", None);
        assert!(matches!(
            s.run(Event::PostFrame, &v, true, &mut warn),
            Outcome::Fail(_)
        ));
    }
}
