//! The `povrs` command: `povrs render`, `povrs lecture`, or POV-Ray's own switches.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::{Args, Parser, Subcommand};
use povrs::cli::pov_switches;
use povrs::{AntialiasOptions, Error, RenderOptions};

/// Renders POV-Ray scene files as POV-Ray 3.7 does.
///
/// POV-Ray's own switches also work: `povrs +Iscene.pov +W640 +H480 +A0.3`.
#[derive(Parser, Debug)]
#[command(name = "povrs", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Render one scene file to PNG.
    Render(RenderArgs),
    /// Render the lecture's sphere series (phong, specular, bumps, planisphere) into a folder.
    Lecture {
        /// Output folder.
        #[arg(long, default_value = "lecture-out")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
}

#[derive(Args, Debug)]
struct RenderArgs {
    /// Scene file (.pov).
    scene: PathBuf,
    /// Output PNG (default: beside the scene, with .png).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(short = 'W', long, default_value_t = 800)]
    width: u32,
    /// Image height in pixels.
    #[arg(short = 'H', long, default_value_t = 600)]
    height: u32,
    /// Anti-aliasing threshold (POV-Ray +A); off when not given.
    #[arg(long, value_name = "THRESHOLD")]
    antialias: Option<f64>,
    /// Anti-aliasing depth (POV-Ray +R).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=9))]
    depth: u32,
    /// Anti-aliasing jitter amount (POV-Ray +J); 0 turns jitter off.
    #[arg(long, default_value_t = 1.0)]
    jitter: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Extra folder for included and image files (POV-Ray +L); repeatable.
    #[arg(short = 'L', long = "library-path")]
    library_paths: Vec<PathBuf>,
    /// Print nothing but errors.
    #[arg(short, long)]
    quiet: bool,
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first() {
        Some(first) if pov_switches::looks_like_pov_command_line(first) => run_pov_style(&args),
        _ => run_subcommand(Cli::parse()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            report(&e);
            ExitCode::FAILURE
        }
    }
}

/// Prints an error: one line with the cause, then the source snippet for scene errors.
fn report(e: &Error) {
    eprintln!("povrs: error: {e}");
    if let Error::Syntax(d) = e {
        let handler = miette::GraphicalReportHandler::new()
            .with_theme(miette::GraphicalTheme::unicode_nocolor());
        let mut out = String::new();
        if handler.render_report(&mut out, d.as_ref()).is_ok() {
            eprintln!("{out}");
        }
    }
}

fn run_subcommand(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Render(a) => {
            let options = RenderOptions {
                width: a.width,
                height: a.height,
                antialias: a.antialias.map(|threshold| AntialiasOptions {
                    threshold,
                    depth: a.depth,
                    jitter: (a.jitter > 0.0).then_some(a.jitter.min(1.0)),
                    ..Default::default()
                }),
                threads: a.threads,
                library_paths: a.library_paths,
            };
            let output = a.output.unwrap_or_else(|| a.scene.with_extension("png"));
            render_to_file(&a.scene, Some(&output), &options, a.quiet)
        }
        Command::Lecture { out, threads } => run_lecture(&out, threads),
    }
}

fn run_pov_style(args: &[String]) -> Result<(), Error> {
    let inv = pov_switches::parse(args).map_err(Error::Options)?;
    for w in &inv.warnings {
        eprintln!("povrs: warning: {w}");
    }
    let Some(input) = inv.input.clone() else {
        return Err(Error::Options(
            "no scene file given (use +Iscene.pov or name the file)".into(),
        ));
    };
    let output = inv.write_file.then(|| {
        inv.output
            .clone()
            .unwrap_or_else(|| input.with_extension("png"))
    });
    render_to_file(&input, output.as_deref(), &inv.options, !inv.verbose)
}

fn render_to_file(
    scene: &Path,
    output: Option<&Path>,
    options: &RenderOptions,
    quiet: bool,
) -> Result<(), Error> {
    options.validate()?;
    let start = Instant::now();
    let loaded = povrs::load_file(scene, options)?;
    for w in &loaded.warnings {
        eprintln!("povrs: {w}");
    }
    let parsed = start.elapsed();
    let image = povrs::render_scene(&loaded.scene, options)?;
    let total = start.elapsed();
    if let Some(out) = output {
        let bytes =
            povrs::image_out::png_bytes(&image).map_err(|e| Error::Encode(e.to_string()))?;
        povrs::image_out::write_atomic(out, &bytes).map_err(|e| Error::io(out, e))?;
        if !quiet {
            eprintln!(
                "povrs: wrote {} ({}x{}, parse {:.3}s, render {:.3}s)",
                out.display(),
                options.width,
                options.height,
                parsed.as_secs_f64(),
                (total - parsed).as_secs_f64()
            );
        }
    }
    Ok(())
}

fn run_lecture(out: &Path, threads: Option<usize>) -> Result<(), Error> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let options = RenderOptions {
        threads,
        ..povrs::lecture::options()
    };
    for s in povrs::lecture::SCENES {
        let name = format!("scenes/lecture/{}.pov", s.name);
        let start = Instant::now();
        let image = povrs::render_source(&name, s.source, &options)?;
        let path = out.join(format!("{}.png", s.name));
        let bytes =
            povrs::image_out::png_bytes(&image).map_err(|e| Error::Encode(e.to_string()))?;
        povrs::image_out::write_atomic(&path, &bytes).map_err(|e| Error::io(&path, e))?;
        println!(
            "{}  {:<38} {}x{} +A{} in {:.2}s",
            path.display(),
            s.caption,
            options.width,
            options.height,
            options.antialias.map_or(0.0, |a| a.threshold),
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
