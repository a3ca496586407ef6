//! A scene cannot read files outside the folders POV-Ray's `povray.conf` rules permit:
//! parent folders, absolute paths, symbolic links and image maps that lead out are
//! refused with a located error, and the file is never read (its text would stop the
//! parse with its own message if it were). Scenes that use files legitimately render.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A scratch tree: `scene/` (the scene's folder), `lib/` (given with `-L`), `outside/`
/// (permitted by nothing), and a `povray.conf` that permits nothing beyond what povrs
/// adds itself (the scene's folder and the library paths).
struct Tree {
    root: PathBuf,
}

impl Tree {
    fn new(name: &str) -> Tree {
        let root =
            std::env::temp_dir().join(format!("povrs-file-access-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        for d in ["scene", "lib", "outside"] {
            fs::create_dir_all(root.join(d)).unwrap();
        }
        let root = root.canonicalize().unwrap();
        fs::write(
            root.join("povray.conf"),
            "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\n",
        )
        .unwrap();
        // Reading this file would stop the parse with this message.
        fs::write(
            root.join("outside/secret.inc"),
            "#error \"the secret was read\"\n",
        )
        .unwrap();
        fs::copy(
            concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/maps/tiles.png"),
            root.join("outside/map.png"),
        )
        .unwrap();
        fs::write(
            root.join("lib/colours.inc"),
            "#declare Lib_Colour = rgb <1, 0.5, 0>;\n",
        )
        .unwrap();
        fs::write(root.join("scene/beside.inc"), "#declare Radius = 1;\n").unwrap();
        Tree { root }
    }

    fn scene(&self, name: &str, body: &str) -> PathBuf {
        let p = self.root.join("scene").join(name);
        fs::write(
            &p,
            format!("#version 3.7;\nglobal_settings {{ assumed_gamma 1 }}\n{body}\n"),
        )
        .unwrap();
        p
    }

    /// Runs povrs on a scene from the tree's root; (success, standard error, image made).
    fn render(&self, scene: &Path) -> (bool, String, bool) {
        self.render_to(scene, &self.root.join("out.png"))
    }

    /// [`Tree::render`], the image written to `out`.
    fn render_to(&self, scene: &Path, out: &Path) -> (bool, String, bool) {
        let _ = fs::remove_file(out);
        let o = Command::new(env!("CARGO_BIN_EXE_povrs"))
            .arg("render")
            .arg(scene)
            .arg("-o")
            .arg(out)
            .args([
                "-W",
                "8",
                "-H",
                "6",
                "-q",
                "--no-system-includes",
                "--povray-conf",
            ])
            .arg(self.root.join("povray.conf"))
            .arg("-L")
            .arg(self.root.join("lib"))
            .current_dir(&self.root)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
        (o.status.success(), stderr, out.exists())
    }
}

impl Drop for Tree {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.root);
    }
}

fn refused(tree: &Tree, scene: &Path, what: &str) {
    let (ok, stderr, image) = tree.render(scene);
    assert!(!ok, "{what}: must fail: {stderr}");
    assert!(!image, "{what}: no image is written");
    assert!(
        !stderr.contains("the secret was read"),
        "{what}: the file was read: {stderr}"
    );
    assert!(stderr.contains("is not permitted"), "{what}: {stderr}");
    assert!(
        stderr.contains(&format!(
            "{}:",
            scene.file_name().unwrap().to_string_lossy()
        )),
        "{what}: located: {stderr}"
    );
}

#[test]
fn escapes_are_refused_and_nothing_is_read() {
    let t = Tree::new("escapes");
    let s = t.scene(
        "parent.pov",
        "#include \"../outside/secret.inc\"\nsphere { 0, 1 }",
    );
    refused(&t, &s, "a parent folder");
    let abs = t.root.join("outside/secret.inc");
    let s = t.scene(
        "absolute.pov",
        &format!("#include \"{}\"\nsphere {{ 0, 1 }}", abs.display()),
    );
    refused(&t, &s, "an absolute path");
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&abs, t.root.join("scene/link.inc")).unwrap();
        let s = t.scene("link.pov", "#include \"link.inc\"\nsphere { 0, 1 }");
        refused(&t, &s, "a symbolic link out of the scene's folder");
    }
    let s = t.scene(
        "image.pov",
        "sphere { 0, 1 pigment { image_map { png \"../outside/map.png\" } } }",
    );
    refused(&t, &s, "an image map outside");
    let s = t.scene("system.pov", "#include \"/etc/passwd\"\nsphere { 0, 1 }");
    refused(&t, &s, "a system file");
}

#[test]
fn data_files_are_checked_too() {
    let t = Tree::new("data");
    let target = t.root.join("outside/written.txt");
    let s = t.scene(
        "write.pov",
        &format!(
            "#fopen F \"{}\" write\n#write (F, \"x\")\n#fclose F\nsphere {{ 0, 1 }}",
            target.display()
        ),
    );
    refused(&t, &s, "#fopen write outside");
    assert!(!target.exists(), "nothing is created");
    let s = t.scene(
        "read.pov",
        "#fopen F \"../outside/secret.inc\" read\n#read (F, X)\nsphere { 0, 1 }",
    );
    refused(&t, &s, "#fopen read outside");
    // The scene's own folder is readable but not writable.
    let s = t.scene("own.pov", "#fopen F \"notes.txt\" write\nsphere { 0, 1 }");
    let own = t.root.join("scene/notes.txt");
    let (ok, stderr, _) = t.render(&s);
    assert!(!ok && stderr.contains("is not permitted"), "{stderr}");
    assert!(!own.exists());
}

#[test]
fn permitted_files_are_read() {
    let t = Tree::new("legit");
    let s = t.scene(
        "legit.pov",
        "#include \"beside.inc\"\n#include \"colours.inc\"\nsphere { 0, Radius pigment { Lib_Colour } }",
    );
    let (ok, stderr, image) = t.render(&s);
    assert!(ok && image, "{stderr}");
    // file_exists says no for a file the scene may not read, so the scene cannot probe.
    let s = t.scene(
        "probe.pov",
        &format!(
            "#if (file_exists(\"{}\")) #error \"probed\" #end\n#if (!file_exists(\"beside.inc\")) #error \"own file missing\" #end\nsphere {{ 0, 1 }}",
            t.root.join("outside/secret.inc").display()
        ),
    );
    let (ok, stderr, _) = t.render(&s);
    assert!(ok, "{stderr}");
    // Debian's rule for the current folder (`read+write* = .`): a scene writes there and
    // reads back what it wrote.
    fs::write(
        t.root.join("povray.conf"),
        "[File I/O Security]\nrestricted\n[Permitted Paths]\nread+write* = .\n",
    )
    .unwrap();
    let s = t.scene(
        "notes.pov",
        "#fopen F \"notes.txt\" write\n#write (F, \"#declare R = 1;\")\n#fclose F\n\
         #fopen G \"notes.txt\" read\n#fclose G\nsphere { 0, 1 }",
    );
    let (ok, stderr, image) = t.render(&s);
    assert!(ok && image, "{stderr}");
    assert_eq!(
        fs::read_to_string(t.root.join("notes.txt")).unwrap(),
        "#declare R = 1;"
    );
}

#[test]
fn fonts_height_fields_and_density_files_are_checked() {
    let t = Tree::new("kinds");
    // Any bytes will do: the rule refuses the file before anything reads it.
    fs::write(t.root.join("outside/font.ttf"), b"not a font").unwrap();
    fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/patterns/blob8.df3"),
        t.root.join("outside/cloud.df3"),
    )
    .unwrap();
    let cases = [
        (
            "font.pov",
            "text { ttf \"../outside/font.ttf\" \"A\" 1, 0 }",
            "a font outside",
        ),
        (
            "height.pov",
            "height_field { png \"../outside/map.png\" }",
            "a height field outside",
        ),
        (
            "density.pov",
            "box { 0, 1 pigment { density_file df3 \"../outside/cloud.df3\" } }",
            "a density file outside",
        ),
    ];
    for (name, body, what) in cases {
        let s = t.scene(name, body);
        refused(&t, &s, what);
    }
}

/// Runs povrs's POV-Ray-style command line from the tree's `scene/` folder with the
/// tree's rules; (success, standard error).
fn pov_style(t: &Tree, args: &[&str]) -> (bool, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_povrs"))
        .args(["--povray-conf"])
        .arg(t.root.join("povray.conf"))
        .args(args)
        .args(["+W8", "+H6", "-D", "-GA"])
        .current_dir(t.root.join("scene"))
        .output()
        .unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn output_files_ini_includes_and_the_output_folder_follow_the_rules() {
    let t = Tree::new("outputs");
    // Writable: the folder `out/` (given as a folder POV-Ray permits).
    fs::create_dir_all(t.root.join("out")).unwrap();
    fs::write(
        t.root.join("povray.conf"),
        format!(
            "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\nread+write = {}\n",
            t.root.join("out").display()
        ),
    )
    .unwrap();
    t.scene("ball.pov", "sphere { 0, 1 pigment { rgb 1 } }");
    let outside = t.root.join("outside");

    // A still whose output an INI file sends outside: refused, nothing written.
    fs::write(
        t.root.join("scene/away.ini"),
        format!(
            "Input_File_Name=ball.pov\nOutput_File_Name={}/stolen.png\n",
            outside.display()
        ),
    )
    .unwrap();
    let (ok, stderr) = pov_style(&t, &["away.ini"]);
    assert!(!ok && stderr.contains("is not permitted"), "{stderr}");
    assert!(!outside.join("stolen.png").exists());

    // An animation's frames sent outside: refused before the first frame.
    let (ok, stderr) = pov_style(
        &t,
        &[
            "+Iball.pov",
            &format!("+O{}/frame", outside.display()),
            "+KFI1",
            "+KFF2",
        ],
    );
    assert!(!ok && stderr.contains("is not permitted"), "{stderr}");
    assert!(fs::read_dir(&outside).unwrap().all(|e| {
        let n = e.unwrap().file_name();
        !n.to_string_lossy().starts_with("frame")
    }));

    // An INI file that includes one outside: refused, the included file is not read.
    fs::write(
        t.root.join("outside/secret.ini"),
        "Output_File_Name=../outside/leak.png\n",
    )
    .unwrap();
    fs::write(
        t.root.join("scene/chain.ini"),
        "Input_File_Name=ball.pov\nInclude_INI=../outside/secret.ini\n",
    )
    .unwrap();
    let (ok, stderr) = pov_style(&t, &["chain.ini", "+O../out/chain.png"]);
    assert!(!ok && stderr.contains("is not permitted"), "{stderr}");
    assert!(!outside.join("leak.png").exists() && !t.root.join("out/chain.png").exists());

    // The folder of an output named on povrs's own command line (the user's choice, not
    // checked) is readable: a scene may include what sits beside its image, though no
    // rule names that folder.
    let elsewhere = t.root.join("elsewhere");
    fs::create_dir_all(&elsewhere).unwrap();
    fs::write(elsewhere.join("made.inc"), "#declare Made = 0.5;\n").unwrap();
    let s = t.scene(
        "reads-output.pov",
        "#include \"../elsewhere/made.inc\"\nsphere { 0, Made pigment { rgb 1 } }",
    );
    let (ok, stderr, image) = t.render_to(&s, &elsewhere.join("read.png"));
    assert!(ok && image, "{stderr}");
    // With the image elsewhere, the same include is refused.
    let (ok, stderr, image) = t.render_to(&s, &t.root.join("out/read.png"));
    assert!(
        !ok && !image && stderr.contains("is not permitted"),
        "{stderr}"
    );
}
