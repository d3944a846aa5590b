//! `--lines lines.txt --voice it --out DIR`: placeholder voice lines from a text file, so a
//! team can run `mien lines` before the recordings exist.

use std::path::PathBuf;

use crate::lines::Line;
use crate::{check, espeak, write_line};

/// The value after `flag` in `args`.
fn value<'a>(args: &'a [String], flag: &str) -> Result<&'a str, String> {
    let i = args
        .iter()
        .position(|a| a == flag)
        .ok_or_else(|| format!("{flag} is required with --lines (usage: voicegen --lines lines.txt --voice it --out DIR)"))?;
    args.get(i + 1)
        .map(String::as_str)
        .ok_or_else(|| format!("{flag} needs a value"))
}

/// A CSV field, quoted when it must be.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// Makes every line of the `--lines` file with `--voice` into `--out`, and its
/// `lines.csv`; a failed check is printed with where it failed and the rest go on.
pub fn run(args: &[String]) -> Result<(), String> {
    let path = value(args, "--lines")?;
    let voice = value(args, "--voice")?;
    let out = PathBuf::from(value(args, "--out")?);
    if let Some(unknown) = args
        .iter()
        .step_by(2)
        .find(|a| !["--lines", "--voice", "--out"].contains(&a.as_str()))
    {
        return Err(format!(
            "unexpected argument {unknown} (usage: voicegen --lines lines.txt --voice it --out DIR)"
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let engine = espeak::Espeak::new()?;
    println!("espeak-ng {}, voice {voice}", engine.version());
    let mut csv = String::from("id,audio,cues,text\n");
    let mut failed = Vec::new();
    let said: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    for (i, said) in said.iter().enumerate() {
        let name = format!("{voice}_{:04}", i + 1);
        let line = Line {
            name: Box::leak(name.clone().into_boxed_str()),
            voice: Box::leak(voice.to_owned().into_boxed_str()),
            text: Box::leak((*said).to_owned().into_boxed_str()),
        };
        let (wav, grid, phones) = match write_line(&engine, &line, &out) {
            Ok(made) => made,
            Err(e) => {
                eprintln!("error: line {} ({said:?}): {e}", i + 1);
                failed.push(name);
                continue;
            }
        };
        if let Err(e) = check::check(&name, &wav, &grid, &phones) {
            eprintln!("error: line {} ({said:?}): check failed: {e}", i + 1);
            failed.push(name.clone());
        }
        csv.push_str(&format!(
            "{name},{name}.wav,{name}.TextGrid,{}\n",
            field(said)
        ));
    }
    let list = out.join("lines.csv");
    std::fs::write(&list, csv).map_err(|e| format!("{}: {e}", list.display()))?;
    println!(
        "{} line(s) in {}; {}",
        said.len(),
        list.display(),
        if failed.is_empty() {
            "every check passed".to_owned()
        } else {
            format!("checks failed: {}", failed.join(", "))
        }
    );
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} of {} line(s) failed their check",
            failed.len(),
            said.len()
        ))
    }
}
