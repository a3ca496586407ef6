//! Finding the example scenes, and the frames the suite renders of the animations.
//!
//! Every `*.pov` file under the examples folder is a scene. A scene is an animation when
//! an `.ini` file in its folder drives it with more than one frame: the ini names the
//! scene (`Input_File_Name=…` or `+I…`) or has the scene's stem, and its frame range
//! (`Initial_Frame`/`Final_Frame` or `+KFI`/`+KFF`, initial frame 1 by default) covers two
//! frames or more. An ini with clock keys but a single frame (the benchmark's
//! `Initial_Frame=1 Final_Frame=1 Clock=0`) renders a still, which stays a still; so do
//! scenes that only read `clock` (defaulting to 0) without an ini, and scenes under the
//! examples' `animations/` folder that no ini drives, as POV-Ray renders them as stills.
//!
//! In POV-Ray 3.7's examples the animations are the 17 scenes of `animations/`, the 21
//! `portfolio/` catalogues (one frame per texture or shape) and `advanced/desk/desk.pov`
//! (four camera positions).
//!
//! **The frames sampled.** Of the frames POV-Ray renders for the ini (its frame range,
//! clocks, `Cyclic_Animation`, subset and `Frame_Step`, as [`crate::animation`] computes
//! them), the suite renders three: the first, the middle one (the `⌊(n − 1) / 2⌋`-th of
//! the `n` frames, counting from 0) and the last; fewer when the animation has fewer
//! frames. Each is a scene of its own in every table, named `SCENE@frameN`
//! (`animations/clockd/clockd.pov@frame10`), and both renderers render it from the same
//! command line: the ini first, then the suite's switches (which override the ini's size,
//! anti-aliasing, output and format keys), then `+SFN +EFN`, so that only frame `N` is
//! rendered, with the clock the whole animation gives it. An animation whose ini leaves
//! no frame to render (a subset outside the range) stays out, as an `animation` row with
//! the reason.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::animation::AnimationOptions;

/// The frame of an animation that a scene of the suite renders.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrameOf {
    /// The ini that drives the animation, a file name in the scene's folder.
    pub ini: String,
    /// The frame number (`+EF`).
    pub number: i64,
    /// The first frame rendered (`+SF`): `number` itself, or for an animation whose
    /// frames read the images of earlier ones, its first frame.
    pub first: i64,
    /// The digits of the frame numbers in the file names.
    pub digits: usize,
}

impl FrameOf {
    /// Whether the earlier frames are rendered first, as the scene reads their images.
    pub fn chained(&self) -> bool {
        self.first < self.number
    }
}

/// One example scene: a still, or one frame of an animation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Scene {
    /// Path relative to the examples folder, with `/` separators
    /// (`advanced/benchmark/benchmark.pov`), followed for a frame by `@frame` and its
    /// number (`animations/clockd/clockd.pov@frame10`); the scene's name in every table.
    pub name: String,
    /// The scene file.
    pub path: PathBuf,
    /// The animation frame rendered; `None` for a still.
    pub frame: Option<FrameOf>,
}

impl Scene {
    /// The folder holding the scene.
    pub fn dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }

    /// The scene's file name.
    pub fn file_name(&self) -> String {
        self.path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }
}

/// The marker between a scene's path and its frame number in the name of a frame.
pub const FRAME_MARK: &str = "@frame";

/// The name of frame `number` of the scene named `scene`.
pub fn frame_name(scene: &str, number: i64) -> String {
    format!("{scene}{FRAME_MARK}{number}")
}

/// A scene's name split into the scene file's path and, for a frame, its number
/// (`a/b.pov@frame10` → `("a/b.pov", Some(10))`).
pub fn split_frame_name(name: &str) -> (&str, Option<i64>) {
    match name.rsplit_once(FRAME_MARK) {
        Some((scene, n)) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
            match n.parse::<i64>() {
                Ok(n) => (scene, Some(n)),
                Err(_) => (name, None),
            }
        }
        _ => (name, None),
    }
}

/// An animation: the scene, its ini, why it is one, and the frames the suite renders.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// The scene file (its `frame` is `None`).
    pub scene: Scene,
    /// Why it counts as an animation (`frames 1 to 27 in allobjects.ini`); for one left
    /// out, also why.
    pub why: String,
    /// The ini that drives it, a file name in the scene's folder.
    pub ini: String,
    /// The frames sampled (see the module's rule), with their clocks; empty when the ini
    /// leaves none, and the animation is left out.
    pub frames: Vec<(i64, f64)>,
    /// The digits of the frame numbers in the file names.
    pub digits: usize,
    /// The first frame of the animation when its scene reads the images of earlier
    /// frames (see [`reads_own_frames`]): each frame sampled is then rendered after the
    /// frames before it, in one run, as POV-Ray renders the whole animation.
    pub chained_from: Option<i64>,
}

impl Animation {
    /// One scene per frame sampled, in frame order.
    pub fn frame_scenes(&self) -> Vec<Scene> {
        self.frames
            .iter()
            .map(|&(number, _)| Scene {
                name: frame_name(&self.scene.name, number),
                path: self.scene.path.clone(),
                frame: Some(FrameOf {
                    ini: self.ini.clone(),
                    number,
                    first: self.chained_from.map_or(number, |f| f.min(number)),
                    digits: self.digits,
                }),
            })
            .collect()
    }
}

/// The scenes of an examples folder.
#[derive(Debug, Clone, Default)]
pub struct Found {
    /// The stills, sorted by name.
    pub scenes: Vec<Scene>,
    /// The animations, sorted by name.
    pub animations: Vec<Animation>,
}

impl Found {
    /// Every scene the suite renders, sorted by name: the stills and the frames sampled of
    /// the animations.
    pub fn renders(&self) -> Vec<Scene> {
        let mut all = self.scenes.clone();
        for a in &self.animations {
            all.extend(a.frame_scenes());
        }
        all.sort_by(|a, b| a.name.cmp(&b.name));
        all
    }

    /// The animations left out: those whose ini leaves no frame to render.
    pub fn left_out(&self) -> Vec<&Animation> {
        self.animations
            .iter()
            .filter(|a| a.frames.is_empty())
            .collect()
    }
}

/// What an `.ini` file says about animation.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct IniAnimation {
    /// The scene it names (`Input_File_Name` or `+I`), as written.
    pub input: Option<String>,
    /// The frame and clock keys (`Initial_Frame` / `+KFI`, …; `Cyclic_Animation` / `+KC`
    /// with `-KC` turning it off); `clock` stays unset.
    pub options: AnimationOptions,
}

impl IniAnimation {
    /// The frame range when it has more than one frame; `None` for a still.
    pub fn frames(&self) -> Option<(i64, i64)> {
        let last = self.options.final_frame?;
        let first = self.options.initial_frame.unwrap_or(1);
        (last > first).then_some((first, last))
    }

    /// The frames the suite renders of the animation, with their clocks: the first, the
    /// middle and the last of those POV-Ray renders (see the module's rule); and the
    /// digits of the frame numbers in file names.
    pub fn sampled_frames(&self) -> Result<(Vec<(i64, f64)>, usize), String> {
        let Some(a) = self.options.animation()? else {
            return Ok((vec![], 1));
        };
        let frames = sample(a.frames.len())
            .into_iter()
            .map(|i| (a.frames[i].number, a.frames[i].clock.clock))
            .collect();
        Ok((frames, a.digits))
    }
}

/// The indices sampled of `n` frames: the first, the middle (`⌊(n − 1) / 2⌋`) and the
/// last, each once, in order.
pub fn sample(n: usize) -> Vec<usize> {
    if n == 0 {
        return vec![];
    }
    let mut v = vec![0, (n - 1) / 2, n - 1];
    v.dedup();
    v
}

/// Whether the scene `text` names, in a string, an image of its own frames: the scene's
/// `stem`, digits, a dot (`"desk1.png"` in `desk.pov`, whose frames show the frame before).
pub fn reads_own_frames(text: &str, stem: &str) -> bool {
    let text = text.to_ascii_lowercase();
    let needle = format!("\"{}", stem.to_ascii_lowercase());
    text.match_indices(&needle).any(|(at, m)| {
        let rest = &text.as_bytes()[at + m.len()..];
        let digits = rest.iter().take_while(|b| b.is_ascii_digit()).count();
        digits > 0 && rest.get(digits) == Some(&b'.')
    })
}

/// Reads the animation settings of an ini file through povrs's own INI keys and switches
/// ([`crate::cli::pov_switches::OPTIONS`]): `Key=Value` lines and `+`/`-` switches,
/// several to a line, on every line (sections included); a later setting wins. A value
/// the option cannot take, an unknown key and a line naming another ini file are passed
/// over, so that one odd line does not hide the rest.
pub fn read_ini(text: &str) -> IniAnimation {
    use crate::cli::{ini, pov_switches};
    let mut s = pov_switches::Settings::default();
    for line in text.lines() {
        let line = ini::strip_comment(line).trim();
        if line.is_empty() || line.starts_with('[') {
            continue;
        }
        if !line.starts_with(['+', '-']) && line.contains('=') {
            let _ = ini::apply_key_value(&mut s, line);
            continue;
        }
        for item in ini::tokens(line) {
            let _ = if item.starts_with(['+', '-']) {
                pov_switches::apply_switch(&mut s, &item)
            } else if item.contains('=') {
                ini::apply_key_value(&mut s, &item)
            } else {
                Ok(())
            };
        }
    }
    IniAnimation {
        input: s.inv.input.map(|p| p.to_string_lossy().into_owned()),
        options: AnimationOptions {
            clock: None,
            ..s.inv.animation
        },
    }
}

/// The file stem of a name, lower-case (`Reflect.POV` → `reflect`).
fn stem(name: &str) -> String {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let base = match base.rsplit_once('.') {
        Some((s, _)) if !s.is_empty() => s,
        _ => base,
    };
    base.to_ascii_lowercase()
}

/// Collects `.pov` and `.ini` files under `dir`, folder by folder, sorted.
fn walk(
    dir: &Path,
    folders: &mut BTreeMap<PathBuf, (Vec<PathBuf>, Vec<PathBuf>)>,
) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let kind = e.file_type()?;
        let path = e.path();
        if kind.is_dir() {
            walk(&path, folders)?;
        } else if kind.is_file() {
            let ext = path
                .extension()
                .map(|x| x.to_string_lossy().to_ascii_lowercase());
            let slot = folders.entry(dir.to_path_buf()).or_default();
            match ext.as_deref() {
                Some("pov") => slot.0.push(path),
                Some("ini") => slot.1.push(path),
                _ => {}
            }
        }
    }
    Ok(())
}

/// Finds the scenes under `root` and sorts out the animations and their frames (see the
/// module's rule).
pub fn find(root: &Path) -> Result<Found, String> {
    let mut folders = BTreeMap::new();
    walk(root, &mut folders).map_err(|e| format!("cannot read {}: {e}", root.display()))?;
    let mut found = Found::default();
    for (povs, inis) in folders.into_values() {
        // stem of the scene driven → (the ini's file name, what it says, why)
        let mut driven: BTreeMap<String, (String, IniAnimation, String)> = BTreeMap::new();
        for ini_path in &inis {
            let Ok(bytes) = std::fs::read(ini_path) else {
                continue;
            };
            let ini = read_ini(&String::from_utf8_lossy(&bytes));
            let Some((first, last)) = ini.frames() else {
                continue;
            };
            let ini_name = ini_path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let why = format!("frames {first} to {last} in {ini_name}");
            let entry = (ini_name.clone(), ini.clone(), why);
            driven
                .entry(stem(&ini_name))
                .or_insert_with(|| entry.clone());
            if let Some(input) = &ini.input {
                driven.entry(stem(input)).or_insert(entry);
            }
        }
        for path in povs {
            let rel = path.strip_prefix(root).unwrap_or(&path);
            let name = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy())
                .collect::<Vec<_>>()
                .join("/");
            let scene = Scene {
                name,
                path: path.clone(),
                frame: None,
            };
            match driven.get(&stem(&scene.file_name())) {
                Some((ini_name, ini, why)) => {
                    let (frames, digits, why) = match ini.sampled_frames() {
                        Ok((f, d)) if f.is_empty() => {
                            (f, d, format!("{why}: the subset leaves no frame to render"))
                        }
                        Ok((f, d)) => (f, d, why.clone()),
                        Err(e) => (vec![], 1, format!("{why}: {e}")),
                    };
                    let text = std::fs::read(&path)
                        .map(|b| String::from_utf8_lossy(&b).into_owned())
                        .unwrap_or_default();
                    let chained_from = reads_own_frames(&text, &stem(&scene.file_name()))
                        .then(|| ini.options.animation().ok().flatten())
                        .flatten()
                        .map(|a| a.start);
                    found.animations.push(Animation {
                        scene,
                        why,
                        ini: ini_name.clone(),
                        frames,
                        digits,
                        chained_from,
                    });
                }
                None => found.scenes.push(scene),
            }
        }
    }
    found.scenes.sort_by(|a, b| a.name.cmp(&b.name));
    found
        .animations
        .sort_by(|a, b| a.scene.name.cmp(&b.scene.name));
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ini_frames_in_keys_and_switches() {
        let ini = read_ini(
            "; comment\nInput_File_Name=allobjects.pov\nInitial_Frame=1\nFinal_Frame=27\n\
             Initial_Clock=0\nFinal_Clock=1\n",
        );
        assert_eq!(ini.input.as_deref(), Some("allobjects.pov"));
        assert_eq!(ini.frames(), Some((1, 27)));
        // The benchmark: clock keys, one frame.
        let ini =
            read_ini("Clock=0\nFinal_Clock=1\nFinal_Frame=1\nInitial_Clock=0\nInitial_Frame=1\n");
        assert_eq!(ini.frames(), None);
        // Switches, several to a line, any case; the initial frame defaults to 1.
        let ini = read_ini("Input_File_Name=splinefollow.pov\n+kf0.1666 +kff20 +kc declare=fp=0\n");
        assert_eq!(ini.frames(), Some((1, 20)));
        assert_eq!(read_ini("+KFI5 +KFF5").frames(), None);
        assert_eq!(
            read_ini("+KFI2 +KFF3 +Iscene.pov").input.as_deref(),
            Some("scene.pov")
        );
        // An empty Final_Frame (a template) and spaces around values.
        assert_eq!(read_ini("Initial_Frame=1\nFinal_Frame=\n").frames(), None);
        assert_eq!(
            read_ini("final_frame = 33 ; comment").frames(),
            Some((1, 33))
        );
        assert_eq!(
            read_ini("Final_Frame=4 ;\nInitial_Frame=1").frames(),
            Some((1, 4))
        );
    }

    #[test]
    fn stems_ignore_case_folders_and_extensions() {
        assert_eq!(stem("Reflect.POV"), "reflect");
        assert_eq!(stem("dir/scene.pov"), "scene");
        assert_eq!(stem("noext"), "noext");
        assert_eq!(stem(".hidden"), ".hidden");
    }

    #[test]
    fn ini_clocks_cyclic_subset_and_step() {
        let ini = read_ini(
            "Initial_Frame=1\nFinal_Frame=20\nInitial_Clock=0\nFinal_Clock=1\n\
             Cyclic_Animation=on ;;comment\nSubset_Start_Frame=2\nSubset_End_Frame=0.5\n\
             Frame_Step=3\n",
        );
        assert_eq!(
            (
                ini.options.initial_clock,
                ini.options.final_clock,
                ini.options.cyclic
            ),
            (Some(0.0), Some(1.0), true)
        );
        assert_eq!(
            (ini.options.subset_start, ini.options.subset_end),
            (Some(2.0), Some(0.5))
        );
        assert_eq!(ini.options.frame_step, Some(3));
        // Switches: +KF is Final_Clock, +KFF Final_Frame, +KI Initial_Clock; -KC turns
        // cyclic off; +STP before +SF.
        let ini = read_ini("+kf0.1666 +kff20 +kc declare=fp=0\n");
        assert_eq!(ini.options.final_clock, Some(0.1666));
        assert_eq!(ini.options.final_frame, Some(20));
        assert!(ini.options.cyclic);
        let ini = read_ini("+KI2 +KFI3 +KFF9 +KC -KC +STP2 +SF4 +EF8");
        assert_eq!(ini.options.initial_clock, Some(2.0));
        assert_eq!(
            (ini.options.initial_frame, ini.options.final_frame),
            (Some(3), Some(9))
        );
        assert!(!ini.options.cyclic);
        assert_eq!(ini.options.frame_step, Some(2));
        assert_eq!(
            (ini.options.subset_start, ini.options.subset_end),
            (Some(4.0), Some(8.0))
        );
        assert!(!read_ini("Cyclic_Animation=off").options.cyclic);
        assert!(read_ini("Cyclic_Animation=true").options.cyclic);
        assert_eq!(read_ini("Final_Clock=abc").options.final_clock, None);
    }

    #[test]
    fn sampling_takes_the_first_middle_and_last_frame() {
        assert_eq!(sample(0), Vec::<usize>::new());
        assert_eq!(sample(1), vec![0]);
        assert_eq!(sample(2), vec![0, 1]);
        assert_eq!(sample(3), vec![0, 1, 2]);
        assert_eq!(sample(4), vec![0, 1, 3]);
        assert_eq!(sample(20), vec![0, 9, 19]);
        assert_eq!(sample(51), vec![0, 25, 50]);
        let frames = |text: &str| read_ini(text).sampled_frames().unwrap();
        // clockd.ini: 20 frames, cyclic, so the clock stops one step short of 1.
        let (f, digits) = frames(
            "Initial_Frame=1\nFinal_Frame=20\nInitial_Clock=0\nFinal_Clock=1\nCyclic_Animation=on",
        );
        assert_eq!(
            f,
            vec![
                (1, 0.0),
                (10, 9.0 * (1.0 / 20.0)),
                (20, 19.0 * (1.0 / 20.0))
            ]
        );
        assert_eq!(digits, 2);
        // Not cyclic: the last frame reaches the final clock.
        let (f, _) = frames("Initial_Frame=1\nFinal_Frame=26\nFinal_Clock=1");
        assert_eq!(
            f,
            vec![
                (1, 0.0),
                (13, 12.0 * (1.0 / 25.0)),
                (26, 25.0 * (1.0 / 25.0))
            ]
        );
        // desk.ini: 4 frames, clocks 1 to 4.
        let (f, digits) = frames("Initial_Frame=1\nFinal_Frame=4\nInitial_Clock=1\nFinal_Clock=4");
        assert_eq!(f, vec![(1, 1.0), (2, 2.0), (4, 4.0)]);
        assert_eq!(digits, 1);
        // splinefollow.ini: +KFF20 +KC, final clock 0.1666; the digits count frame 21.
        let (f, digits) = frames("+kf0.1666 +kff20 +kc declare=fp=0");
        assert_eq!(f.iter().map(|x| x.0).collect::<Vec<_>>(), vec![1, 10, 20]);
        assert_eq!(digits, 2);
        // The ini's own subset and step choose among the frames rendered.
        let (f, _) = frames("Final_Frame=20\nSubset_Start_Frame=5\nFrame_Step=4");
        assert_eq!(f.iter().map(|x| x.0).collect::<Vec<_>>(), vec![5, 9, 17]);
        assert_eq!(f[1].1, 8.0 * (1.0 / 19.0));
        // A subset that leaves nothing; a still.
        assert!(frames("Final_Frame=5\nSubset_Start_Frame=9").0.is_empty());
        assert!(frames("Initial_Frame=1\nFinal_Frame=1").0.is_empty());
    }

    #[test]
    fn frame_names_and_own_frame_images() {
        assert_eq!(frame_name("a/b.pov", 10), "a/b.pov@frame10");
        assert_eq!(split_frame_name("a/b.pov@frame10"), ("a/b.pov", Some(10)));
        assert_eq!(split_frame_name("a/b.pov"), ("a/b.pov", None));
        assert_eq!(split_frame_name("a/b.pov@frame"), ("a/b.pov@frame", None));
        assert_eq!(
            split_frame_name("a/b.pov@framex1"),
            ("a/b.pov@framex1", None)
        );
        assert!(reads_own_frames(
            "image_map { png \"desk3.png\" once }",
            "desk"
        ));
        assert!(reads_own_frames("png \"Desk12.PNG\"", "desk"));
        assert!(!reads_own_frames("png \"desk.png\"", "desk"));
        assert!(!reads_own_frames("png \"desktop1.png\"", "desk"));
        assert!(!reads_own_frames("png \"other1.png\"", "desk"));
    }

    #[test]
    fn animations_are_found_by_ini_with_their_frames() {
        let root = std::env::temp_dir().join(format!("povrs-scenes-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let write = |p: &str, text: &str| {
            let p = root.join(p);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        };
        write("advanced/still.pov", "");
        write("advanced/desk/desk.pov", "image_map { png \"desk1.png\" }");
        write(
            "advanced/desk/desk.ini",
            "Input_File_Name=desk.pov\nInitial_Frame=1\nFinal_Frame=4\n",
        );
        write("advanced/bench/benchmark.pov", "");
        write(
            "advanced/bench/benchmark.ini",
            "Clock=0\nInitial_Frame=1\nFinal_Frame=1\n",
        );
        // Named by the ini's stem although the ini names another file.
        write("demo/reflection/reflection.pov", "");
        write(
            "demo/reflection/reflection.ini",
            "Input_File_Name=reflect.pov\nFinal_Frame=10\n",
        );
        // Named by Input_File_Name with another stem.
        write("portfolio/cat.pov", "");
        write("portfolio/other.pov", "");
        write(
            "portfolio/render_cat.ini",
            "Input_File_Name=cat.pov\nFinal_Frame=27\n",
        );
        // A subset beyond the frames: left out.
        write("portfolio/none.pov", "");
        write(
            "portfolio/none.ini",
            "Final_Frame=5\nSubset_Start_Frame=9\n",
        );
        // The animations folder without an ini: a still.
        write("animations/noini/noini.pov", "");
        write("animations.pov", "");
        write("readme.txt", "");
        let found = find(&root).unwrap();
        let stills: Vec<&str> = found.scenes.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(
            stills,
            vec![
                "advanced/bench/benchmark.pov",
                "advanced/still.pov",
                "animations.pov",
                "animations/noini/noini.pov",
                "portfolio/other.pov",
            ]
        );
        let anims: Vec<(&str, &str, &str, Vec<i64>)> = found
            .animations
            .iter()
            .map(|a| {
                (
                    a.scene.name.as_str(),
                    a.why.as_str(),
                    a.ini.as_str(),
                    a.frames.iter().map(|f| f.0).collect(),
                )
            })
            .collect();
        assert_eq!(
            anims,
            vec![
                (
                    "advanced/desk/desk.pov",
                    "frames 1 to 4 in desk.ini",
                    "desk.ini",
                    vec![1, 2, 4]
                ),
                (
                    "demo/reflection/reflection.pov",
                    "frames 1 to 10 in reflection.ini",
                    "reflection.ini",
                    vec![1, 5, 10]
                ),
                (
                    "portfolio/cat.pov",
                    "frames 1 to 27 in render_cat.ini",
                    "render_cat.ini",
                    vec![1, 14, 27]
                ),
                (
                    "portfolio/none.pov",
                    "frames 1 to 5 in none.ini: the subset leaves no frame to render",
                    "none.ini",
                    vec![]
                ),
            ]
        );
        // desk.pov shows its earlier frames: each frame sampled is rendered from frame 1.
        assert_eq!(found.animations[0].chained_from, Some(1));
        assert_eq!(found.animations[1].chained_from, None);
        let left: Vec<&str> = found
            .left_out()
            .iter()
            .map(|a| a.scene.name.as_str())
            .collect();
        assert_eq!(left, vec!["portfolio/none.pov"]);
        let renders = found.renders();
        let names: Vec<&str> = renders.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names.len(), 5 + 9);
        assert!(names.windows(2).all(|w| w[0] < w[1]), "{names:?}");
        let desk4 = renders
            .iter()
            .find(|s| s.name == "advanced/desk/desk.pov@frame4")
            .unwrap();
        assert_eq!(
            desk4.frame,
            Some(FrameOf {
                ini: "desk.ini".into(),
                number: 4,
                first: 1,
                digits: 1
            })
        );
        assert!(desk4.frame.as_ref().unwrap().chained());
        assert_eq!(desk4.file_name(), "desk.pov");
        let cat14 = renders
            .iter()
            .find(|s| s.name == "portfolio/cat.pov@frame14")
            .unwrap();
        let f = cat14.frame.as_ref().unwrap();
        assert_eq!((f.first, f.number, f.digits), (14, 14, 2));
        assert!(!f.chained());
        assert_eq!(found.scenes[1].dir(), root.join("advanced"));
        assert_eq!(found.scenes[1].file_name(), "still.pov");
        assert!(find(&root.join("missing")).is_err());
        let _ = std::fs::remove_dir_all(&root);
    }
}
