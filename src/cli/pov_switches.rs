//! POV-Ray's command-line switches (`+Iscene.pov +W640 +H480 +A0.3 -D ...`) and the INI
//! options they stand for (`Width=640`), so that povrs can stand in for `povray` in
//! scripts. One table, [`OPTIONS`], names each option's switch and INI keys and the one
//! handler both go through; [`super::ini`] reads INI files with it.
//!
//! Switch matching is case-insensitive and takes the longest switch name that starts the
//! argument, as POV-Ray does. As POV-Ray's reference states, a switch's `+` turns a
//! feature on and `-` off, and switches that only set a value accept either sign.

use std::path::PathBuf;

use super::ini;
use crate::file_access::FileAccess;
use crate::image_out::FileKind;
use crate::options::{AntialiasOptions, RenderOptions};

/// What a POV-Ray style command line asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct PovInvocation {
    /// Scene file (`+I`, `Input_File_Name` or a bare `.pov` file name).
    pub input: Option<PathBuf>,
    /// Output file (`+O`); `None` means beside the scene with `.png`.
    pub output: Option<PathBuf>,
    /// Whether to write a file at all (`-F` turns it off).
    pub write_file: bool,
    /// `Some(true)` for `+V` (print statistics), `Some(false)` for `-V` (print nothing
    /// but errors), `None` when neither is given.
    pub verbose: Option<bool>,
    /// Render options.
    pub options: RenderOptions,
    /// The clock and frame options (`+K`, `+KFI`, `+KFF`, `+KI`, `+KF`, `+KC`, `+SF`,
    /// `+EF`, `+STP`).
    pub animation: crate::animation::AnimationOptions,
    /// `+C` (`Continue_Trace`): leave an output file that already exists as it is.
    pub continue_trace: bool,
    /// The shell-out commands and their return actions (`Pre_Scene_Command`, …).
    pub shellouts: super::shellout::Shellouts,
    /// Switches that were accepted but have no effect in povrs, or were not understood.
    pub warnings: Vec<String>,
    /// The `povray.ini` read before the command line, if any.
    pub default_ini: Option<PathBuf>,
    /// What that file asked that povrs does not do: shown with `+V` only, as the file
    /// applies to every run.
    pub notes: Vec<String>,
}

/// The settings as the switches and INI options given so far leave them; anti-aliasing
/// and jitter are kept apart from [`RenderOptions`] because `-A` and `-J` keep the
/// threshold and amount for a later `+A` or `+J`, as POV-Ray's reference describes.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Everything but anti-aliasing.
    pub inv: PovInvocation,
    antialias: bool,
    aa: AntialiasOptions,
    jitter: bool,
    jitter_amount: f64,
    /// Where the option being applied was read (`file.ini:4`), when from an INI file.
    pub place: Option<String>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            inv: PovInvocation {
                input: None,
                output: None,
                write_file: true,
                verbose: None,
                options: RenderOptions::default(),
                animation: Default::default(),
                continue_trace: false,
                shellouts: Default::default(),
                warnings: Vec::new(),
                default_ini: None,
                notes: Vec::new(),
            },
            antialias: false,
            aa: AntialiasOptions::default(),
            jitter: true,
            jitter_amount: 1.0,
            place: None,
        }
    }
}

impl Settings {
    /// The invocation these settings make.
    pub fn finish(mut self) -> PovInvocation {
        // An amount of 0 or less turns jitter off (POV-Ray's reference, Jitter_Amount).
        self.aa.jitter =
            (self.jitter && self.jitter_amount > 0.0).then_some(self.jitter_amount.min(1.0));
        self.inv.options.antialias = self.antialias.then_some(self.aa);
        let format = self.inv.options.output_format;
        if self.inv.write_file {
            self.inv.warnings.extend(format.ignored_alpha());
        }
        if matches!(format.kind, FileKind::Exr | FileKind::Hdr) && format.bits != 8 {
            self.inv.warnings.push(format!(
                "{} files have their own encoding; the bits per colour are ignored",
                if format.kind == FileKind::Exr {
                    "OpenEXR"
                } else {
                    "HDR"
                }
            ));
        }
        self.inv
    }
}

/// What one switch or INI option hands its handler.
#[derive(Debug, Clone, Copy)]
pub struct OptionArg<'a> {
    /// `Some(true)` for `+X` or `Key=on`, `Some(false)` for `-X` or `Key=off`, `None`
    /// for an INI key that only sets a value.
    pub on: Option<bool>,
    /// The value: what follows the switch name (`None` when nothing does), or an INI
    /// key's value.
    pub value: Option<&'a str>,
    /// The switch or `Key=Value` as written, for messages.
    pub shown: &'a str,
}

/// How an INI key's value is handed to the handler.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyKind {
    /// A boolean (`Antialias=on`): becomes [`OptionArg::on`].
    Bool,
    /// A number, name or path (`Width=640`): becomes [`OptionArg::value`].
    Value,
}

/// A handler: applies one switch or INI option, or says why it cannot.
pub type Handler = fn(&mut Settings, &OptionArg) -> Result<(), String>;

/// One row of [`OPTIONS`]: a switch, an INI key, or both, and their shared handler.
#[derive(Debug, Clone, Copy)]
pub struct OptionRow {
    /// The switch name without its sign (`W` for `+W640`), if there is one.
    pub switch: Option<&'static str>,
    /// The INI key (`Width`), if there is one; matched case-insensitively.
    pub key: Option<&'static str>,
    /// How the INI key's value is read.
    pub kind: KeyKind,
    /// What the option does.
    pub apply: Handler,
}

const fn row(
    switch: Option<&'static str>,
    key: Option<&'static str>,
    kind: KeyKind,
    apply: Handler,
) -> OptionRow {
    OptionRow {
        switch,
        key,
        kind,
        apply,
    }
}

use KeyKind::{Bool, Value};

/// Every switch and INI key povrs knows, with what it does. Keys POV-Ray has but povrs
/// does not implement are here too, so that they warn by name.
pub const OPTIONS: &[OptionRow] = &[
    row(Some("I"), Some("Input_File_Name"), Value, input),
    row(Some("O"), Some("Output_File_Name"), Value, output),
    row(Some("W"), Some("Width"), Value, width),
    row(Some("H"), Some("Height"), Value, height),
    row(Some("A"), Some("Antialias"), Bool, antialias),
    row(None, Some("Antialias_Threshold"), Value, antialias),
    row(Some("AM"), Some("Sampling_Method"), Value, sampling_method),
    row(Some("AG"), Some("Antialias_Gamma"), Value, antialias_gamma),
    row(Some("R"), Some("Antialias_Depth"), Value, antialias_depth),
    row(Some("J"), Some("Jitter"), Bool, jitter),
    row(None, Some("Jitter_Amount"), Value, jitter),
    row(Some("WT"), Some("Work_Threads"), Value, work_threads),
    row(Some("L"), Some("Library_Path"), Value, library_path),
    row(Some("V"), Some("Verbose"), Bool, verbose),
    row(Some("F"), Some("Output_to_File"), Bool, output_type),
    row(None, Some("Output_File_Type"), Value, output_type),
    row(None, Some("Bits_Per_Color"), Value, bits_per_color),
    row(Some("BS"), Some("Render_Block_Size"), Value, block_size),
    row(Some("UA"), Some("Output_Alpha"), Bool, output_alpha),
    row(Some("MV"), Some("Version"), Value, version),
    // Display, pause, quality, abort tests: no effect on the image file.
    row(Some("D"), Some("Display"), Bool, display),
    row(None, Some("Video_Mode"), Value, no_effect),
    row(None, Some("Palette"), Value, no_effect),
    row(None, Some("Display_Gamma"), Value, no_effect),
    row(Some("P"), Some("Pause_When_Done"), Bool, pause),
    row(Some("Q"), Some("Quality"), Value, no_effect),
    row(Some("X"), Some("Test_Abort"), Bool, no_effect),
    row(None, Some("Test_Abort_Count"), Value, no_effect),
    // Text streams: on the console as povrs prints them; files are not written.
    row(Some("GA"), Some("All_Console"), Bool, text_stream),
    row(None, Some("All_File"), Value, text_stream),
    row(Some("GD"), Some("Debug_Console"), Bool, text_stream),
    row(None, Some("Debug_File"), Value, text_stream),
    row(Some("GF"), Some("Fatal_Console"), Bool, text_stream),
    row(None, Some("Fatal_File"), Value, text_stream),
    row(Some("GR"), Some("Render_Console"), Bool, text_stream),
    row(None, Some("Render_File"), Value, text_stream),
    row(Some("GS"), Some("Statistic_Console"), Bool, text_stream),
    row(None, Some("Statistic_File"), Value, text_stream),
    row(Some("GW"), Some("Warning_Console"), Bool, text_stream),
    row(None, Some("Warning_File"), Value, text_stream),
    row(Some("GP"), Some("Append_File"), Bool, no_effect),
    // Animation.
    row(Some("K"), Some("Clock"), Value, clock),
    row(Some("KFI"), Some("Initial_Frame"), Value, initial_frame),
    row(Some("KFF"), Some("Final_Frame"), Value, final_frame),
    row(Some("KI"), Some("Initial_Clock"), Value, initial_clock),
    row(Some("KF"), Some("Final_Clock"), Value, final_clock),
    row(Some("SF"), Some("Subset_Start_Frame"), Value, subset_start),
    row(Some("EF"), Some("Subset_End_Frame"), Value, subset_end),
    row(Some("STP"), Some("Frame_Step"), Value, frame_step),
    row(Some("KC"), Some("Cyclic_Animation"), Bool, cyclic),
    row(Some("UF"), Some("Field_Render"), Bool, unsupported),
    row(Some("UO"), Some("Odd_Field"), Bool, unsupported),
    // A partial render: one rectangle of the full-size image.
    row(Some("SR"), Some("Start_Row"), Value, start_row),
    row(Some("ER"), Some("End_Row"), Value, end_row),
    row(Some("SC"), Some("Start_Column"), Value, start_column),
    row(Some("EC"), Some("End_Column"), Value, end_column),
    // Parsing and output options povrs does not implement (and Declare, which it does).
    row(None, Some("Declare"), Value, declare),
    row(Some("HI"), Some("Include_Header"), Value, unsupported),
    row(Some("C"), Some("Continue_Trace"), Bool, continue_trace),
    row(Some("GI"), Some("Create_Ini"), Value, unsupported),
    row(None, Some("File_Gamma"), Value, unsupported),
    row(None, Some("Dither"), Bool, unsupported),
    row(None, Some("Dither_Method"), Value, unsupported),
    row(None, Some("Compression"), Value, unsupported),
    row(
        Some("MI"),
        Some("Max_Image_Buffer_Memory"),
        Value,
        unsupported,
    ),
    row(Some("SP"), Some("Preview_Start_Size"), Value, unsupported),
    row(Some("EP"), Some("Preview_End_Size"), Value, unsupported),
    row(Some("WL"), Some("Warning_Level"), Value, unsupported),
    // Bounding and rendering order: povrs picks its own.
    row(Some("MB"), Some("Bounding"), Bool, unsupported),
    row(None, Some("Bounding_Threshold"), Value, unsupported),
    row(Some("BM"), Some("Bounding_Method"), Value, unsupported),
    row(None, Some("BSP_MaxDepth"), Value, unsupported),
    row(None, Some("BSP_BaseAccessCost"), Value, unsupported),
    row(None, Some("BSP_ChildAccessCost"), Value, unsupported),
    row(None, Some("BSP_IsectCost"), Value, unsupported),
    row(None, Some("BSP_MissChance"), Value, unsupported),
    row(Some("UL"), Some("Light_Buffer"), Bool, unsupported),
    row(Some("UV"), Some("Vista_Buffer"), Bool, unsupported),
    row(Some("UR"), Some("Remove_Bounds"), Bool, unsupported),
    row(Some("SU"), Some("Split_Unions"), Bool, unsupported),
    row(Some("UD"), Some("Draw_Vistas"), Bool, unsupported),
    row(Some("RP"), Some("Render_Pattern"), Value, unsupported),
    row(Some("RS"), Some("Render_Block_Step"), Value, unsupported),
    row(Some("HR"), Some("High_Reproducibility"), Bool, unsupported),
    row(Some("RF"), Some("Radiosity_File_Name"), Value, unsupported),
    row(Some("RFI"), Some("Radiosity_From_File"), Bool, unsupported),
    row(Some("RFO"), Some("Radiosity_To_File"), Bool, unsupported),
    row(
        Some("RVP"),
        Some("Radiosity_Vain_Pretrace"),
        Bool,
        unsupported,
    ),
    // Shell-out commands: INI files only.
    row(None, Some("Pre_Scene_Command"), Value, shell_command),
    row(None, Some("Pre_Frame_Command"), Value, shell_command),
    row(None, Some("Post_Scene_Command"), Value, shell_command),
    row(None, Some("Post_Frame_Command"), Value, shell_command),
    row(None, Some("User_Abort_Command"), Value, shell_command),
    row(None, Some("Fatal_Error_Command"), Value, shell_command),
    row(None, Some("Pre_Scene_Return"), Value, shell_command),
    row(None, Some("Pre_Frame_Return"), Value, shell_command),
    row(None, Some("Post_Scene_Return"), Value, shell_command),
    row(None, Some("Post_Frame_Return"), Value, shell_command),
    row(None, Some("User_Abort_Return"), Value, shell_command),
    row(None, Some("Fatal_Error_Return"), Value, shell_command),
];

/// The row of the longest switch name that starts `body` (the switch without its sign),
/// ignoring case.
pub fn find_switch(body: &str) -> Option<(&'static OptionRow, &'static str)> {
    let upper = body.to_ascii_uppercase();
    OPTIONS
        .iter()
        .filter_map(|r| r.switch.map(|s| (r, s)))
        .filter(|(_, s)| upper.starts_with(s))
        .max_by_key(|(_, s)| s.len())
}

/// The row of an INI key, ignoring case.
pub fn find_key(key: &str) -> Option<&'static OptionRow> {
    OPTIONS
        .iter()
        .find(|r| r.key.is_some_and(|k| k.eq_ignore_ascii_case(key)))
}

fn num<T: std::str::FromStr>(a: &OptionArg) -> Result<T, String> {
    let v = a.value.unwrap_or("");
    v.trim()
        .parse()
        .map_err(|_| format!("`{}`: `{v}` is not a valid number", a.shown))
}

/// The value, which must not be empty.
fn text<'a>(a: &OptionArg<'a>) -> Result<&'a str, String> {
    match a.value {
        Some(v) if !v.is_empty() => Ok(v),
        _ => Err(format!("`{}`: a file name or folder is needed", a.shown)),
    }
}

fn input(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.input = Some(PathBuf::from(text(a)?));
    Ok(())
}

/// `+Ofile`; `+O-` and `-O-` (or `stdout`) write the image to standard output, as in
/// POV-Ray; `-O` alone writes no file.
fn output(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if matches!(a.value, Some("-" | "stdout")) {
        s.inv.output = Some(PathBuf::from("-"));
        s.inv.write_file = true;
    } else if a.on == Some(false) {
        s.inv.write_file = false;
    } else {
        s.inv.output = Some(PathBuf::from(text(a)?));
    }
    Ok(())
}

fn width(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.options.width = num(a)?;
    Ok(())
}

fn height(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.options.height = num(a)?;
    Ok(())
}

/// `+A[n.n]`, `-A[n.n]`, `Antialias=bool`, `Antialias_Threshold=n.n`.
fn antialias(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if let Some(on) = a.on {
        s.antialias = on;
    }
    if a.value.is_some_and(|v| !v.is_empty()) {
        s.aa.threshold = num(a)?;
    }
    Ok(())
}

fn sampling_method(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let m: u32 = num(a)?;
    if m != 1 {
        s.inv.warnings.push(format!(
            "`{}`: only anti-aliasing method 1 is implemented; using it",
            a.shown
        ));
    }
    Ok(())
}

fn antialias_gamma(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.aa.gamma = num(a)?;
    Ok(())
}

/// The anti-aliasing depth, which POV-Ray's reference bounds to 1–9: clamped to that range.
fn antialias_depth(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.aa.depth = num::<u32>(a)?.clamp(1, 9);
    Ok(())
}

/// `+J[n.n]`, `-J[n.n]`, `Jitter=bool`, `Jitter_Amount=n.n`.
fn jitter(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if let Some(on) = a.on {
        s.jitter = on;
    }
    if a.value.is_some_and(|v| !v.is_empty()) {
        s.jitter_amount = num(a)?;
    }
    Ok(())
}

fn work_threads(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let n: usize = num(a)?;
    s.inv.options.threads = Some(n.max(1));
    Ok(())
}

/// Repeatable; a path given twice counts once, as POV-Ray's reference says.
fn library_path(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let p = PathBuf::from(text(a)?);
    if !s.inv.options.library_paths.contains(&p) {
        s.inv.options.library_paths.push(p);
    }
    Ok(())
}

fn verbose(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.verbose = Some(a.on.unwrap_or(true));
    Ok(())
}

/// `+F[x[n]]`, `-F[x[n]]`, `Output_to_File=bool`, `Output_File_Type=x`.
fn output_type(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if let Some(on) = a.on {
        s.inv.write_file = on;
    }
    let v = a.value.unwrap_or("").trim().to_ascii_uppercase();
    let Some(letter) = v.chars().next() else {
        return Ok(());
    };
    use crate::image_out::FileKind;
    let format = &mut s.inv.options.output_format;
    match letter {
        'N' => format.kind = FileKind::Png,
        'P' => format.kind = FileKind::Ppm,
        'T' => format.kind = FileKind::Targa,
        'C' => format.kind = FileKind::TargaRle,
        'E' => format.kind = FileKind::Exr,
        'H' => format.kind = FileKind::Hdr,
        _ => {
            s.inv.warnings.push(format!(
                "`{}`: povrs writes PNG, PPM, Targa, OpenEXR and HDR files (N, P, T, C, E, \
                 H); writing PNG",
                a.shown
            ));
            format.kind = FileKind::Png;
            return Ok(());
        }
    }
    // `+FN16`: the bits per colour follow the letter.
    let bits = &v[1..];
    if !bits.is_empty() {
        let n: u32 = bits
            .parse()
            .map_err(|_| format!("`{}`: `{bits}` is not a number of bits", a.shown))?;
        set_bits(s, n, a.shown);
    }
    Ok(())
}

/// Sets the bits per colour channel of the output: 16 where the format has them (PNG,
/// PPM), else 8, with a warning for other counts.
fn set_bits(s: &mut Settings, n: u32, shown: &str) {
    let written = match n {
        1..=8 => 8,
        9..=16 => 16,
        _ => 8,
    };
    if n != 8 && n != 16 {
        s.inv.warnings.push(format!(
            "`{shown}`: povrs writes 8 or 16 bits per colour; writing {written}"
        ));
    }
    s.inv.options.output_format.bits = written;
}

fn bits_per_color(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let n: u32 = num(a)?;
    set_bits(s, n, a.shown);
    Ok(())
}

fn block_size(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let n: u32 = num(a)?;
    if n != crate::render::BLOCK_SIZE {
        s.inv.warnings.push(format!(
            "`{}`: povrs renders in blocks of {} pixels",
            a.shown,
            crate::render::BLOCK_SIZE
        ));
    }
    Ok(())
}

/// `+UA`, `-UA`, `Output_Alpha=bool`: an alpha channel in the image file.
fn output_alpha(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if let Some(on) = a.on {
        s.inv.options.output_format.alpha = on;
    }
    Ok(())
}

fn version(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.warnings.push(format!(
        "`{}`: the language version option is not supported yet; use #version",
        a.shown
    ));
    Ok(())
}

fn clock(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.clock = Some(num(a)?);
    Ok(())
}

/// A frame number: an integer (POV-Ray's option type), written with or without a
/// fraction that is dropped.
fn frame_number(a: &OptionArg) -> Result<i64, String> {
    let v = a.value.unwrap_or("").trim();
    v.parse::<i64>()
        .ok()
        .or_else(|| {
            v.parse::<f64>()
                .ok()
                .filter(|f| f.is_finite() && f.abs() < 1e15)
                .map(|f| f as i64)
        })
        .ok_or_else(|| format!("`{}`: `{v}` is not a frame number", a.shown))
}

fn initial_frame(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.initial_frame = Some(frame_number(a)?);
    Ok(())
}

fn final_frame(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.final_frame = Some(frame_number(a)?);
    Ok(())
}

fn initial_clock(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.initial_clock = Some(num(a)?);
    Ok(())
}

fn final_clock(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.final_clock = Some(num(a)?);
    Ok(())
}

fn subset_start(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.subset_start = Some(num(a)?);
    Ok(())
}

fn subset_end(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.subset_end = Some(num(a)?);
    Ok(())
}

fn frame_step(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.frame_step = Some(frame_number(a)?);
    Ok(())
}

/// `+KC`, `-KC`, `Cyclic_Animation=bool`.
fn cyclic(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.animation.cyclic = a.on.unwrap_or(true);
    Ok(())
}

/// `+C`, `-C`, `Continue_Trace=bool`.
fn continue_trace(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    s.inv.continue_trace = a.on.unwrap_or(true);
    Ok(())
}

/// One bound of a partial render (`+SR0.25`, `End_Column=100`): a float, read when the
/// render starts as a fraction of the image or a pixel number
/// ([`crate::render::region`]).
fn region_bound(
    s: &mut Settings,
    a: &OptionArg,
    bound: fn(&mut crate::render::region::Region) -> &mut Option<f64>,
) -> Result<(), String> {
    let v: f64 = num(a)?;
    if !v.is_finite() {
        return Err(format!("`{}`: `{v}` is not a finite number", a.shown));
    }
    *bound(s.inv.options.region.get_or_insert_with(Default::default)) = Some(v);
    Ok(())
}

fn start_row(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    region_bound(s, a, |r| &mut r.start_row)
}

fn end_row(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    region_bound(s, a, |r| &mut r.end_row)
}

fn start_column(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    region_bound(s, a, |r| &mut r.start_column)
}

fn end_column(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    region_bound(s, a, |r| &mut r.end_column)
}

/// `+D` (`Display=on`): accepted, with a note that povrs opens no preview window.
fn display(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    note_when_on(
        s,
        a,
        "povrs shows no preview window; the image goes to the output file",
    )
}

/// `+P` (`Pause_When_Done=on`): accepted, with a note that povrs does not wait.
fn pause(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    note_when_on(
        s,
        a,
        "povrs has no preview window to keep open, so it does not pause",
    )
}

/// A [`NOTE`] naming the option as given, unless it is turned off.
fn note_when_on(s: &mut Settings, a: &OptionArg, why: &str) -> Result<(), String> {
    if a.on != Some(false) {
        s.inv.warnings.push(format!("{NOTE}`{}`: {why}", a.shown));
    }
    Ok(())
}

/// Marks an entry of [`PovInvocation::warnings`] that is a note: an option accepted
/// without effect, printed as `povrs: note: …`.
pub const NOTE: &str = "note: ";

fn no_effect(_: &mut Settings, _: &OptionArg) -> Result<(), String> {
    Ok(())
}

/// A text stream sent to a file (`+GAfile`, `All_File=file`) warns: povrs writes none.
fn text_stream(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if a.value
        .is_some_and(|v| !v.is_empty() && ini::boolean(v) != Some(false))
    {
        s.inv.warnings.push(format!(
            "`{}`: povrs does not write text streams to files; ignored",
            a.shown
        ));
    }
    Ok(())
}

/// `Declare=NAME=VALUE`: a float declared before the scene is read; repeatable.
fn declare(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let d = crate::options::parse_declare(a.value.unwrap_or(""))
        .map_err(|e| format!("`{}`: {e}", a.shown))?;
    s.inv.options.declares.retain(|(n, _)| *n != d.0);
    s.inv.options.declares.push(d);
    Ok(())
}

/// An option POV-Ray has and povrs does not implement; turning it off says nothing, as
/// off is what povrs does.
fn unsupported(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    if a.on != Some(false) || a.value.is_some_and(|v| !v.is_empty()) {
        s.inv
            .warnings
            .push(format!("`{}`: not supported by povrs; ignored", a.shown));
    }
    Ok(())
}

/// A shell-out key (`Pre_Scene_Command=…`, `Pre_Scene_Return=…`): kept, to be run
/// where `[Shellout Security]` allows it.
fn shell_command(s: &mut Settings, a: &OptionArg) -> Result<(), String> {
    let key = a.shown.split('=').next().unwrap_or("").trim();
    if !s
        .inv
        .shellouts
        .set(key, a.value.unwrap_or(""), s.place.as_deref())
    {
        return Err(format!("`{}`: not a shell-out key", a.shown));
    }
    Ok(())
}

/// True when `arg` looks like a POV-Ray switch, a bare scene file, an INI file (with or
/// without a `[Label]`) or a `Key=Value` option rather than a povrs subcommand.
pub fn looks_like_pov_command_line(first: &str) -> bool {
    let lower = first.to_ascii_lowercase();
    first.starts_with('+')
        || (first.starts_with('-') && !first.starts_with("--") && first.len() > 1 && first != "-h")
        || lower.ends_with(".pov")
        || lower.ends_with(".ini")
        || (first.contains('[') && first.ends_with(']'))
        || (!first.starts_with('-') && first.contains('='))
}

/// Applies one switch (`+W640`, `-D`).
pub fn apply_switch(s: &mut Settings, arg: &str) -> Result<(), String> {
    let (on, body) = match arg.chars().next() {
        Some('+') => (true, &arg[1..]),
        Some('-') => (false, &arg[1..]),
        _ => return Err(format!("`{arg}` is not a switch")),
    };
    let Some((row, name)) = find_switch(body) else {
        s.inv
            .warnings
            .push(format!("unknown switch `{arg}` ignored"));
        return Ok(());
    };
    let value = &body[name.len()..];
    let a = OptionArg {
        on: Some(on),
        value: (!value.is_empty()).then_some(value),
        shown: arg,
    };
    (row.apply)(s, &a)
}

/// Parses POV-Ray style arguments (without the program name), reading the INI files they
/// name; `access` decides which INI files named inside INI files may be read.
///
/// The `povray.ini` POV-Ray reads first ([`crate::sdl::include::default_ini`]: `$POVINI`,
/// `./povray.ini`, the user's, the system's) is read before the arguments, as POV-Ray
/// reads it, so its settings (Debian's sets `Verbose=On` and the library paths) apply
/// unless the command line changes them.
pub fn parse(args: &[String], access: &FileAccess) -> Result<PovInvocation, String> {
    parse_after(args, access, crate::sdl::include::default_ini().as_deref())
}

/// Parses like [`parse`], reading `default_ini` (if any) in place of the `povray.ini`
/// POV-Ray would read.
pub fn parse_after(
    args: &[String],
    access: &FileAccess,
    default_ini: Option<&std::path::Path>,
) -> Result<PovInvocation, String> {
    let mut s = Settings::default();
    if let Some(ini) = default_ini {
        ini::apply_default_ini(&mut s, ini, access)?;
        s.inv.notes = std::mem::take(&mut s.inv.warnings);
        s.inv.default_ini = Some(ini.to_path_buf());
    }
    for arg in args {
        ini::apply_item(&mut s, arg, access, 0)?;
    }
    Ok(s.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    fn parse(a: &[String]) -> Result<PovInvocation, String> {
        super::parse_after(a, &FileAccess::unrestricted(), None)
    }

    #[test]
    fn typical_command_line() {
        let inv = parse(&args(
            "+Iscene.pov +Oout.png +W640 +H480 +A0.3 +R3 -D -V +FN +WT2 +Linc",
        ))
        .unwrap();
        assert_eq!(inv.input, Some(PathBuf::from("scene.pov")));
        assert_eq!(inv.output, Some(PathBuf::from("out.png")));
        assert_eq!((inv.options.width, inv.options.height), (640, 480));
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.depth, aa.jitter), (0.3, 3, Some(1.0)));
        assert_eq!(inv.options.threads, Some(2));
        assert_eq!(inv.options.library_paths, vec![PathBuf::from("inc")]);
        assert_eq!(inv.verbose, Some(false));
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
    }

    #[test]
    fn defaults_and_switch_order() {
        let inv = parse(&args("scene.pov")).unwrap();
        assert_eq!((inv.options.width, inv.options.height), (800, 600));
        assert_eq!(inv.options.antialias, None);
        assert_eq!(inv.verbose, None);
        assert_eq!(parse(&args("+V scene.pov")).unwrap().verbose, Some(true));
        // +A then -A: off; -J turns jitter off; lower case works.
        let inv = parse(&args("+a0.2 -j +r2 scene.pov")).unwrap();
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.depth, aa.jitter), (0.2, 2, None));
        let inv = parse(&args("+A -A scene.pov")).unwrap();
        assert_eq!(inv.options.antialias, None);
        // -A0.1 keeps the threshold for a later +A; +J0.5 then -J then +J: 0.5 again.
        let inv = parse(&args("-A0.1 +J0.5 -J +J +A scene.pov")).unwrap();
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.jitter), (0.1, Some(0.5)));
        let inv = parse(&args("+A +J0 scene.pov")).unwrap();
        assert_eq!(inv.options.antialias.unwrap().jitter, None);
    }

    #[test]
    fn alpha_and_float_formats() {
        use crate::image_out::FileKind;
        let inv = parse(&args("+UA +FE scene.pov")).unwrap();
        let f = inv.options.output_format;
        assert_eq!((f.kind, f.alpha), (FileKind::Exr, true));
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
        let inv = parse(&args("Output_Alpha=on Output_File_Type=H scene.pov")).unwrap();
        let f = inv.options.output_format;
        assert_eq!(
            (f.kind, f.alpha, f.extension()),
            (FileKind::Hdr, true, "hdr")
        );
        // HDR has no alpha channel: POV-Ray warns and writes the colours.
        assert_eq!(inv.warnings.len(), 1, "{:?}", inv.warnings);
        assert!(inv.warnings[0].contains("alpha"));
        let inv = parse(&args("+UA -UA +FP scene.pov")).unwrap();
        assert!(!inv.options.output_format.alpha);
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
        // The bits per colour do not apply to OpenEXR.
        let inv = parse(&args("+FE16 scene.pov")).unwrap();
        assert_eq!(inv.warnings.len(), 1, "{:?}", inv.warnings);
    }

    #[test]
    fn display_and_pause_are_accepted_with_a_note() {
        let inv = parse(&args("+D +P scene.pov")).unwrap();
        assert_eq!(inv.warnings.len(), 2, "{:?}", inv.warnings);
        assert!(inv.warnings.iter().all(|w| w.starts_with(NOTE)));
        assert!(inv.warnings[0].contains("`+D`") && inv.warnings[1].contains("`+P`"));
        assert!(parse(&args("-D -P scene.pov")).unwrap().warnings.is_empty());
    }

    #[test]
    fn longest_switch_name_wins() {
        // +HI is Include_Header, not +H with "I"; +WL is Warning_Level, not +W.
        let inv = parse(&args("+HIdefs.inc +WL2 +W10 scene.pov")).unwrap();
        assert_eq!(inv.options.width, 10);
        assert_eq!(inv.warnings.len(), 2, "{:?}", inv.warnings);
        assert!(inv.warnings[0].contains("+HIdefs.inc"));
    }

    #[test]
    fn unknown_switches_warn_bad_numbers_fail() {
        let inv = parse(&args("+Zfoo +Iscene.pov")).unwrap();
        assert_eq!(inv.warnings.len(), 1);
        assert!(parse(&args("+Wabc")).unwrap_err().contains("+Wabc"));
    }

    #[test]
    fn every_key_and_switch_is_listed_once() {
        let mut keys: Vec<String> = OPTIONS
            .iter()
            .filter_map(|r| r.key.map(str::to_ascii_lowercase))
            .collect();
        let mut switches: Vec<&str> = OPTIONS.iter().filter_map(|r| r.switch).collect();
        let (k, s) = (keys.len(), switches.len());
        keys.sort();
        keys.dedup();
        switches.sort();
        switches.dedup();
        assert_eq!((keys.len(), switches.len()), (k, s));
    }

    #[test]
    fn the_default_povray_ini_comes_first() {
        let dir = std::env::temp_dir().join(format!("povrs-default-ini-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ini = dir.join("povray.ini");
        std::fs::write(
            &ini,
            "Width = 320\nHeight = 240\nVerbose=On\nBounding_Threshold = 3\nLibrary_Path=\"/usr/share/povray-3.7/include\"\n",
        )
        .unwrap();
        let inv = super::parse_after(
            &args("+W100 scene.pov"),
            &FileAccess::unrestricted(),
            Some(&ini),
        )
        .unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        // The command line wins over the file; what the file sets otherwise stays.
        assert_eq!((inv.options.width, inv.options.height), (100, 240));
        assert_eq!(inv.verbose, Some(true));
        assert_eq!(
            inv.options.library_paths,
            vec![PathBuf::from("/usr/share/povray-3.7/include")]
        );
        assert_eq!(inv.default_ini, Some(ini));
        // The file's unsupported keys are notes, not warnings.
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
        assert_eq!(inv.notes.len(), 1);
        assert!(
            inv.notes[0].contains("Bounding_Threshold"),
            "{:?}",
            inv.notes
        );
    }

    #[test]
    fn partial_render_bounds() {
        use crate::render::region::{Area, Region};
        let inv = parse(&args("+SR0.25 -ER0.5 +sc10 +EC100 +W160 +H120 scene.pov")).unwrap();
        let r = inv.options.region.unwrap();
        assert_eq!(
            r,
            Region {
                start_row: Some(0.25),
                end_row: Some(0.5),
                start_column: Some(10.0),
                end_column: Some(100.0),
            }
        );
        // The size given after the bounds counts: fractions are read at render time.
        assert_eq!(
            inv.options.area().unwrap(),
            Area {
                left: 9,
                top: 30,
                right: 100,
                bottom: 60
            }
        );
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
        assert_eq!(parse(&args("scene.pov")).unwrap().options.region, None);
        for bad in ["+SR", "+ERx", "+SCnan", "+EC1e999"] {
            assert!(parse(&args(bad)).unwrap_err().contains(bad), "{bad}");
        }
        // Outside the image: refused when the options are checked.
        let inv = parse(&args("+SR121 +H120 scene.pov")).unwrap();
        let e = inv.options.validate().unwrap_err().to_string();
        assert!(e.contains("start row 121"), "{e}");
    }

    #[test]
    fn detection() {
        assert!(looks_like_pov_command_line("+Ia.pov"));
        assert!(looks_like_pov_command_line("-D"));
        assert!(looks_like_pov_command_line("a.pov"));
        assert!(looks_like_pov_command_line("a.ini"));
        assert!(looks_like_pov_command_line("res.ini[Low]"));
        assert!(looks_like_pov_command_line("res[Low]"));
        assert!(looks_like_pov_command_line("Width=320"));
        assert!(!looks_like_pov_command_line("render"));
        assert!(!looks_like_pov_command_line("--help"));
    }
}
