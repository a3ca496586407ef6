//! Command-line helpers shared by the `povrs` binary: POV-Ray's own `+X`/`-X` switches.

pub mod pov_switches;
