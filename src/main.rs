//! The `povrs` command: `povrs render`, `lecture`, `compare`, `check`, `suite`, `contact-sheet`,
//! `merge`, `generate`, or POV-Ray's own switches and INI files. Each subcommand lives in a
//! module of `povrs::cli`.

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use povrs::Error;
use povrs::cli::{check, compare, contact_sheet, merge, pov_switches, render, suite};

/// Renders POV-Ray scene files as POV-Ray 3.7 does.
///
/// POV-Ray's own switches and INI files also work: `povrs +Iscene.pov +W640 +H480 +A0.3`,
/// `povrs settings.ini[Label] +W320`.
#[derive(Parser, Debug)]
#[command(name = "povrs", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Render one scene file to PNG.
    Render(render::RenderArgs),
    /// Render the lecture's series (phong, specular, the bunny's flat/Gouraud/Phong shading)
    /// into a folder.
    Lecture(render::LectureArgs),
    /// Compare two images: PSNR, mean difference, pixels within 1 and 2 levels, largest
    /// difference. Exit status 0 when the given thresholds hold, 1 when not, 2 on error.
    Compare(compare::CompareArgs),
    /// Render the reference manifest's scenes and compare them with POV-Ray's images;
    /// optionally write an HTML report. Exit status 0 when all pass, 1 when not, 2 on error.
    Check(check::CheckArgs),
    /// Render POV-Ray's example scenes with POV-Ray and povrs and compare them: the
    /// scoreboard, with what stops povrs. Exit status 1 below the floor, 2 on error.
    Suite(suite::SuiteArgs),
    /// Compose the lecture series (POV-Ray, povrs, heat map) into one PNG.
    ContactSheet(contact_sheet::ContactSheetArgs),
    /// Join the parts of a render written with `render --shard K/N` into the whole
    /// image, byte for byte what one render writes.
    Merge(merge::MergeArgs),
    /// Write a procedural test scene: a displaced sphere as a mesh2 with vertex normals.
    Generate(render::GenerateArgs),
}

fn main() -> ExitCode {
    // The build targets x86-64-v3 (.cargo/config.toml): say so instead of crashing on a
    // processor without AVX2.
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    if !(std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")) {
        eprintln!(
            "povrs: error: this build needs a processor with AVX2 and FMA; rebuild with \
             RUSTFLAGS=\"-C target-cpu=x86-64\" cargo build --release"
        );
        return ExitCode::from(1);
    }
    povrs::image_out::exit_cleanly_on_signals();
    let args: Vec<String> = std::env::args().skip(1).collect();
    // povrs's file-rule flags may come before a POV-Ray style command line.
    let pov_args = render::AccessFlags::take_from(&args).map_or(Vec::new(), |(_, rest)| rest);
    if pov_args
        .first()
        .is_some_and(|first| pov_switches::looks_like_pov_command_line(first))
    {
        return finish(render::run_pov_style(&args), 1);
    }
    match Cli::parse().command {
        Command::Render(a) => finish(render::run(a), 1),
        Command::Lecture(a) => finish(render::run_lecture(a), 1),
        Command::ContactSheet(a) => finish(contact_sheet::run(a), 1),
        Command::Generate(a) => finish(render::run_generate(a), 1),
        Command::Merge(a) => finish(merge::run(a), 1),
        Command::Compare(a) => verdict(compare::run(a)),
        Command::Check(a) => verdict(check::run(a)),
        Command::Suite(a) => verdict(suite::run(a)),
    }
}

/// Exit status of a command that succeeds or fails: 0, or `code` after printing the error.
fn finish(result: Result<(), Error>, code: u8) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            report(&e);
            ExitCode::from(code)
        }
    }
}

/// Exit status of a command that gates: 0 when it holds, 1 when not, 2 on error.
fn verdict(result: Result<bool, Error>) -> ExitCode {
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            report(&e);
            ExitCode::from(2)
        }
    }
}

/// Prints an error: one line with the cause, then the source snippet for scene errors.
fn report(e: &Error) {
    eprintln!("povrs: error: {e}");
    if let Error::Syntax(d) = e {
        for step in &d.chain {
            eprintln!("  {step}");
        }
        eprintln!("{}", povrs::sdl::diagnostic::render_diagnostic(d.as_ref()));
    }
}
