//! Finding the example scenes and leaving out the animations.
//!
//! Every `*.pov` file under the examples folder is a scene, except an animation, which is
//! a scene that
//!
//! * is driven by an `.ini` file in its folder that asks for more than one frame: the ini
//!   names the scene (`Input_File_Name=…` or `+I…`) or has the scene's stem, and its frame
//!   range (`Initial_Frame`/`Final_Frame` or `+KFI`/`+KFF`, initial frame 1 by default)
//!   covers two frames or more. An ini with clock keys but a single frame (the benchmark's
//!   `Initial_Frame=1 Final_Frame=1 Clock=0`) renders a still, which stays in; or
//! * lies under a top-level folder named `animations`, the examples' own section of
//!   animation demos (`animations.htm`), whether or not an ini drives it.
//!
//! In POV-Ray 3.7's examples this leaves out the 17 scenes of `animations/`, the 22
//! `portfolio/` scenes (one frame per texture or shape of a catalogue) and
//! `advanced/desk/desk.pov` (four camera positions). Scenes that only read `clock`
//! (defaulting to 0) without an ini stay in, as POV-Ray renders them as stills.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One example scene.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Scene {
    /// Path relative to the examples folder, with `/` separators
    /// (`advanced/benchmark/benchmark.pov`); the scene's name in every table.
    pub name: String,
    /// The scene file.
    pub path: PathBuf,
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

/// A scene left out as an animation, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Animation {
    /// The scene.
    pub scene: Scene,
    /// Why it counts as an animation (`frames 1 to 27 in allobjects.ini`).
    pub why: String,
}

/// The scenes of an examples folder.
#[derive(Debug, Clone, Default)]
pub struct Found {
    /// The stills, sorted by name.
    pub scenes: Vec<Scene>,
    /// The animations left out, sorted by name.
    pub animations: Vec<Animation>,
}

/// What an `.ini` file says about animation.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct IniAnimation {
    /// The scene it names (`Input_File_Name` or `+I`), as written.
    pub input: Option<String>,
    /// `Initial_Frame` / `+KFI`.
    pub initial_frame: Option<i64>,
    /// `Final_Frame` / `+KFF`.
    pub final_frame: Option<i64>,
}

impl IniAnimation {
    /// The frame range when it has more than one frame; `None` for a still.
    pub fn frames(&self) -> Option<(i64, i64)> {
        let last = self.final_frame?;
        let first = self.initial_frame.unwrap_or(1);
        (last > first).then_some((first, last))
    }
}

/// An integer as POV-Ray's ini reader accepts one (`27`, ` 33`, `4.0`).
fn ini_number(s: &str) -> Option<i64> {
    let s = s.trim().trim_matches('"');
    s.parse::<i64>()
        .ok()
        .or_else(|| s.parse::<f64>().ok().map(|f| f as i64))
}

/// Reads the animation settings of an ini file: `Key=Value` lines (case-insensitive keys,
/// `;` starts a comment) and `+`/`-` switches, several to a line.
pub fn read_ini(text: &str) -> IniAnimation {
    let mut ini = IniAnimation::default();
    for line in text.lines() {
        let line = line.split(';').next().unwrap_or("").trim();
        if line.is_empty() || line.starts_with('[') {
            continue;
        }
        if !line.starts_with(['+', '-'])
            && let Some((key, value)) = line.split_once('=')
        {
            let value = value.trim();
            match key.trim().to_ascii_lowercase().as_str() {
                "input_file_name" if !value.is_empty() => {
                    ini.input = Some(value.trim_matches('"').to_string());
                }
                "initial_frame" => ini.initial_frame = ini_number(value).or(ini.initial_frame),
                "final_frame" => ini.final_frame = ini_number(value).or(ini.final_frame),
                _ => {}
            }
            continue;
        }
        for switch in line.split_whitespace() {
            let Some(body) = switch.strip_prefix(['+', '-']) else {
                continue;
            };
            let upper = body.to_ascii_uppercase();
            if let Some(v) = upper.strip_prefix("KFI") {
                ini.initial_frame = ini_number(v).or(ini.initial_frame);
            } else if let Some(v) = upper.strip_prefix("KFF") {
                ini.final_frame = ini_number(v).or(ini.final_frame);
            } else if upper.starts_with('I') && body.len() > 1 {
                ini.input = Some(body[1..].trim_matches('"').to_string());
            }
        }
    }
    ini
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

/// Finds the scenes under `root` and sorts out the animations (see the module's rule).
pub fn find(root: &Path) -> Result<Found, String> {
    let mut folders = BTreeMap::new();
    walk(root, &mut folders).map_err(|e| format!("cannot read {}: {e}", root.display()))?;
    let mut found = Found::default();
    for (povs, inis) in folders.into_values() {
        // stem of the scene driven → why it is an animation
        let mut driven: BTreeMap<String, String> = BTreeMap::new();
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
            driven.entry(stem(&ini_name)).or_insert_with(|| why.clone());
            if let Some(input) = &ini.input {
                driven.entry(stem(input)).or_insert(why);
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
            };
            let file = scene.file_name();
            let why = driven.get(&stem(&file)).cloned().or_else(|| {
                scene
                    .name
                    .split('/')
                    .next()
                    .filter(|top| {
                        top.eq_ignore_ascii_case("animations") && scene.name.contains('/')
                    })
                    .map(|_| "in the examples' animations/ folder".to_string())
            });
            match why {
                Some(why) => found.animations.push(Animation { scene, why }),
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
    fn animations_are_left_out_by_ini_and_by_folder() {
        let root = std::env::temp_dir().join(format!("povrs-scenes-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let write = |p: &str, text: &str| {
            let p = root.join(p);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        };
        write("advanced/still.pov", "");
        write("advanced/desk/desk.pov", "");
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
        // The animations folder, with or without an ini.
        write("animations/noini/noini.pov", "");
        write("animations/top.pov", "");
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
                "portfolio/other.pov",
            ]
        );
        let anims: Vec<(&str, &str)> = found
            .animations
            .iter()
            .map(|a| (a.scene.name.as_str(), a.why.as_str()))
            .collect();
        assert_eq!(
            anims,
            vec![
                ("advanced/desk/desk.pov", "frames 1 to 4 in desk.ini"),
                (
                    "animations/noini/noini.pov",
                    "in the examples' animations/ folder"
                ),
                ("animations/top.pov", "in the examples' animations/ folder"),
                (
                    "demo/reflection/reflection.pov",
                    "frames 1 to 10 in reflection.ini"
                ),
                ("portfolio/cat.pov", "frames 1 to 27 in render_cat.ini"),
            ]
        );
        assert_eq!(found.scenes[1].dir(), root.join("advanced"));
        assert_eq!(found.scenes[1].file_name(), "still.pov");
        assert!(find(&root.join("missing")).is_err());
        let _ = std::fs::remove_dir_all(&root);
    }
}
