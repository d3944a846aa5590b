//! End-to-end test of `mien studio` in a real browser: Debian's Chromium, headless,
//! driven by playwright-core (tests/studio_browser.mjs). Skipped with a message when
//! either is missing; `.ci/run` installs both where it can (playwright-core under
//! target/studio-browser, as `npm install --prefix target/studio-browser playwright-core`).

mod studio_support;
mod support;

use std::path::PathBuf;
use std::process::Command;

use studio_support::Studio;
use support::root;

/// The browser and the playwright-core folder, or why the test cannot run.
fn browser() -> Result<(PathBuf, PathBuf), String> {
    let chromium = std::env::var_os("MIEN_CHROMIUM")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    let playwright = std::env::var_os("MIEN_PLAYWRIGHT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/studio-browser"))
        .join("node_modules/playwright-core");
    if !chromium.is_file() {
        return Err(format!(
            "no Chromium at {} (apt-get install chromium)",
            chromium.display()
        ));
    }
    if !playwright.join("package.json").is_file() {
        return Err(format!(
            "no playwright-core in {} (npm install --prefix target/studio-browser playwright-core)",
            playwright.display()
        ));
    }
    let node = Command::new("node").arg("--version").output();
    if !node.is_ok_and(|o| o.status.success()) {
        return Err("no node on the PATH".to_owned());
    }
    Ok((chromium, playwright))
}

#[test]
fn the_page_shows_the_face_and_answers_every_control() {
    let (chromium, playwright) = match browser() {
        Ok(found) => found,
        Err(why) => {
            eprintln!("note: skipping the studio's browser test: {why}");
            return;
        }
    };
    let studio = Studio::start(&["timelines/greeting.ron"]);
    let mut command = Command::new("node");
    command
        .arg(root().join("tests/studio_browser.mjs"))
        .arg(&studio.url)
        .env("MIEN_PLAYWRIGHT", &playwright)
        .env("MIEN_CHROMIUM", &chromium);
    let out = command.output().expect("node runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    assert!(
        out.status.success(),
        "the browser checks failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("every check passed"), "{stdout}");
}
