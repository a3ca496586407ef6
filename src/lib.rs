//! povrs renders POV-Ray scene files the way POV-Ray 3.7 does.
//!
//! The pipeline has one module per stage:
//! [`sdl`] (scene text → syntax tree) → [`scene`] (resolved camera, lights, objects,
//! materials) → [`accel`] (obvhs BVH) → [`render`] (rays, lighting, anti-aliasing) →
//! [`image_out`] (gamma, quantisation, PNG).
//!
//! ```no_run
//! let options = povrs::RenderOptions { width: 320, height: 240, ..Default::default() };
//! let image = povrs::render_file("scenes/lecture/phong-5.pov".as_ref(), &options)?;
//! image.save("phong-5.png").unwrap();
//! # Ok::<(), povrs::Error>(())
//! ```

#![warn(missing_docs)]

pub mod accel;
pub mod animation;
pub mod cli;
pub mod compare;
mod error;
pub mod file_access;
pub mod image_out;
pub mod lecture;
pub mod manifest;
pub mod options;
pub mod procedural;
pub mod render;
pub mod scene;
pub mod sdl;
#[cfg(test)]
mod test_rng;
pub mod vm;

use std::path::Path;

pub use error::Error;
pub use options::{AntialiasOptions, RenderOptions, Shading};
use sdl::diagnostic::Warning;

/// A parsed and resolved scene, ready to render, with the warnings met on the way.
#[derive(Debug, Clone)]
pub struct LoadedScene {
    /// The scene.
    pub scene: scene::Scene,
    /// Warnings from parsing and resolving (POV-Ray prints the same kinds).
    pub warnings: Vec<Warning>,
}

/// Parses and resolves scene text. `name` is used in messages. Image files are looked for
/// in the current folder, then in `options.library_paths`, then among the files embedded
/// with the lecture scenes ([`lecture::EMBEDDED_FILES`]).
pub fn load_source(name: &str, text: &str, options: &RenderOptions) -> Result<LoadedScene, Error> {
    let files = scene::build::FileResolver {
        base_dir: None,
        library_paths: &options.library_paths,
        embedded: lecture::EMBEDDED_FILES,
        access: None,
    };
    load_source_with(name, text, options, &files)
}

/// Parses and resolves scene text, reading the files it names through `files`.
pub fn load_source_with(
    name: &str,
    text: &str,
    options: &RenderOptions,
    files: &scene::build::FileResolver,
) -> Result<LoadedScene, Error> {
    load_source_file_with(&sdl::SourceFile::new(name, text), options, files)
}

/// Parses and resolves a source file already read; image files are looked for as by
/// [`load_source`].
pub fn load_source_file(
    file: &sdl::SourceFile,
    options: &RenderOptions,
) -> Result<LoadedScene, Error> {
    let files = scene::build::FileResolver {
        base_dir: None,
        library_paths: &options.library_paths,
        embedded: lecture::EMBEDDED_FILES,
        access: None,
    };
    load_source_file_with(file, options, &files)
}

/// Parses and resolves a source file already read, reading the files it names through
/// `files`.
pub fn load_source_file_with(
    file: &sdl::SourceFile,
    options: &RenderOptions,
    files: &scene::build::FileResolver,
) -> Result<LoadedScene, Error> {
    let ctx = sdl::ParseContext {
        image_width: options.width as f64,
        image_height: options.height as f64,
        file_access: readable_access(options, files.base_dir),
        scene_dir: files.base_dir.map(Path::to_path_buf),
        library_paths: options.library_paths.clone(),
        max_file_bytes: options.max_file_bytes,
        max_loop_iterations: options.max_loop_iterations,
        echo_debug: options.echo_debug,
        system_includes: options.system_includes,
        declares: options.declares.clone(),
        frame: options.frame,
        input_file_name: Path::new(&file.name)
            .file_name()
            .map(|f| f.to_string_lossy().into_owned()),
        ..Default::default()
    };
    let access = ctx.file_access.clone();
    let ast = sdl::parse_scene(file, ctx).map_err(Error::Syntax)?;
    let files = scene::build::FileResolver {
        access: Some(&access),
        ..*files
    };
    let built = scene::build::build_scene_with(file, ast, &files).map_err(Error::Syntax)?;
    Ok(LoadedScene {
        scene: built.scene,
        warnings: built.warnings,
    })
}

/// The file rules for one scene: `options.file_access`, with the scene's folder and the
/// library paths (those given and, when searched, POV-Ray's own) readable as POV-Ray
/// makes them.
fn readable_access(options: &RenderOptions, scene_dir: Option<&Path>) -> file_access::FileAccess {
    let mut access = options.file_access.clone();
    if let Some(d) = scene_dir {
        // An empty folder (a scene named without one) resolves to the current folder.
        access.permit(d, false);
    }
    for l in &options.library_paths {
        access.permit(l, false);
    }
    if options.system_includes {
        for l in sdl::include::system_library_paths() {
            access.permit(&l, false);
        }
    }
    access
}

/// Reads, parses and resolves a scene file. Image files are looked for in the scene's
/// folder, the current folder, then `options.library_paths`.
pub fn load_file(path: &Path, options: &RenderOptions) -> Result<LoadedScene, Error> {
    let bytes = read_limited(path, options.max_file_bytes)?;
    let file = sdl::SourceFile::from_bytes(path.display().to_string(), bytes);
    let files = scene::build::FileResolver {
        base_dir: path.parent(),
        library_paths: &options.library_paths,
        embedded: &[],
        access: None,
    };
    load_source_file_with(&file, options, &files)
}

/// Reads a whole file, refusing one larger than `limit` bytes before reading it.
fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let f = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let len = f.metadata().map_err(|e| Error::io(path, e))?.len();
    if len > limit {
        return Err(Error::Options(format!(
            "{}: the file is {len} bytes, more than the limit of {limit} (--max-file-size)",
            path.display()
        )));
    }
    let mut bytes = Vec::with_capacity(len as usize);
    // `take` also bounds files that grow while being read (or report no size).
    f.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > limit {
        return Err(Error::Options(format!(
            "{}: the file is more than the limit of {limit} bytes (--max-file-size)",
            path.display()
        )));
    }
    Ok(bytes)
}

/// Renders a loaded scene to an 8-bit RGB image.
pub fn render_scene(
    scene: &scene::Scene,
    options: &RenderOptions,
) -> Result<image::RgbImage, Error> {
    Ok(render_scene_with(scene, options, &|_| {})?.0)
}

/// Renders a loaded scene to the bytes of its image file in `options.output_format`
/// (only its band, with the band recorded, for a shard), with the render statistics.
/// `progress` is as for [`render_scene_with`].
pub fn render_scene_file_with(
    scene: &scene::Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(Vec<u8>, render::stats::RenderStats), Error> {
    options.validate()?;
    let gamma = scene.settings.gamma;
    let (bytes, stats) = render::in_pool(options, || {
        let (fb, stats) = render::render_with(scene, options, progress);
        let bytes = match &options.shard {
            None => image_out::file_bytes(&fb, gamma, options.output_format),
            Some(band) => image_out::png_bytes_with_text(
                &image_out::rows(&image_out::encode(&fb, gamma), band.top, band.bottom),
                &[(
                    render::shard::KEYWORD,
                    &band.label(options.width, options.height),
                )],
            )
            .map_err(|e| e.to_string()),
        };
        (bytes, stats)
    });
    Ok((bytes.map_err(Error::Encode)?, stats))
}

/// Renders a loaded scene like [`render_scene`], also returning the render statistics.
/// `progress` is called after each finished block with its pixel count (see
/// [`render::render_with`]); it has no effect on the image.
pub fn render_scene_with(
    scene: &scene::Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(image::RgbImage, render::stats::RenderStats), Error> {
    options.validate()?;
    Ok(render::in_pool(options, || {
        let (fb, stats) = render::render_with(scene, options, progress);
        (image_out::encode(&fb, scene.settings.gamma), stats)
    }))
}

/// Renders scene text to an image.
pub fn render_source(
    name: &str,
    text: &str,
    options: &RenderOptions,
) -> Result<image::RgbImage, Error> {
    options.validate()?;
    let loaded = load_source(name, text, options)?;
    render_scene(&loaded.scene, options)
}

/// Reads and renders a scene file to an image.
pub fn render_file(path: &Path, options: &RenderOptions) -> Result<image::RgbImage, Error> {
    options.validate()?;
    let loaded = load_file(path, options)?;
    render_scene(&loaded.scene, options)
}
