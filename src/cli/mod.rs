//! The `povrs` command's subcommands, one module each, and POV-Ray's own `+X`/`-X`
//! switches. `src/main.rs` only parses the command line and dispatches here.

pub mod check;
pub mod compare;
pub mod contact_sheet;
pub mod ini;
pub mod merge;
pub mod pov_switches;
pub mod povray;
pub mod progress;
pub mod render;
pub mod report;
pub mod scratch;
pub mod shellout;
pub mod suite;
