//! Drives a character live, as a game does: a live timeline, the engine in real time,
//! emotion targets with transitions, a voice line started now, mouth dampening
//! changed on the fly, frames received once per game frame.
//!
//! The game loop here steps a manual clock at 60 Hz, so the run is the same every
//! time and takes no real time; a game passes its audio clock (`AudioClock`) or the
//! wall clock (`WallClock`) instead.
//!
//!     cargo run -p mien-timeline --example live_character

use std::error::Error;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use mien_core::{BlendMode, Channel, MixRules, RegionSet, RuleSet};
use mien_timeline::{
    Character, Command, DampeningChange, EmotionChange, EmotionTarget, Engine, EngineOptions,
    Layer, ManualClock, Mode, Timeline, Voice, VoiceOptions,
};

const FPS: f64 = 60.0;

fn main() -> Result<(), Box<dyn Error>> {
    let mut timeline = Timeline::live(RuleSet::arya2009(), MixRules::builtin(), BlendMode::Eu, FPS);
    timeline.characters.push(Character::new("Mia"));
    timeline.add_track(0, "mood")?;

    let voices = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices");
    let line = Voice::from_files(
        &voices.join("en_greeting.wav"),
        Some(&voices.join("en_greeting.TextGrid")),
        &VoiceOptions::default(),
    )?;
    for warning in &line.warnings {
        eprintln!("warning: {warning}");
    }

    let clock = ManualClock::new();
    let options = EngineOptions {
        capacity: 8,
        endless: true,
        ..EngineOptions::new(Mode::RealTime)
    };
    let engine = Engine::spawn(timeline, Arc::new(clock.clone()), options)?;

    // What the game asks for, by game frame.
    let mut script: Vec<(u64, Command)> = vec![
        (
            0,
            Command::SetEmotion(EmotionChange::new(
                EmotionTarget::mix([("joy", 100.0)]),
                0.5,
            )),
        ),
        (30, Command::StartVoice(Box::new(line.voice))),
        (
            90,
            Command::SetEmotion(EmotionChange::new(
                EmotionTarget::mix([("surprise", 80.0)]),
                0.4,
            )),
        ),
        (
            120,
            Command::SetDampening(DampeningChange {
                layer: Layer::Speech,
                regions: RegionSet::MOUTH,
                gain: 0.3,
                transition_s: 0.25,
            }),
        ),
    ];
    script.reverse();

    println!("frame  time_s  jaw      corner_l  corner_r  lip_aperture");
    for step in 0..=180u64 {
        // The game's frame: issue this frame's commands, move the clock, take the face.
        while script.last().is_some_and(|(at, _)| *at == step) {
            let (_, command) = script.pop().expect("a command is due");
            let done = engine.stats().commands_applied + engine.stats().commands_rejected;
            engine.send(command).map_err(|_| "the engine has stopped")?;
            // Wait until it is applied, so it takes effect at this frame's time on
            // every run (a game on a running clock does not need to).
            while engine.stats().commands_applied + engine.stats().commands_rejected == done {
                std::thread::yield_now();
            }
        }
        clock.set(step as f64 / FPS);
        let frame = engine.frames().recv_timeout(Duration::from_secs(10))?;
        if step % 15 == 0 {
            let f = &frame.sampled.frame;
            println!(
                "{:5}  {:6.3}  {:7.2}  {:8.2}  {:8.2}  {:7.2}",
                frame.index,
                frame.time_s(),
                f[Channel::OpenCloseJaw],
                f[Channel::LowerRaiseMouthCornerLeft],
                f[Channel::LowerRaiseMouthCornerRight],
                frame.sampled.lip_aperture,
            );
        }
    }
    while let Ok(rejected) = engine.rejected().try_recv() {
        eprintln!("rejected at {} s: {}", rejected.at_s, rejected.error);
    }
    let stats = engine.shutdown()?;
    println!(
        "frames sent {}, dropped {} (replaced {}, skipped {}), commands applied {}, rejected {}",
        stats.frames_sent,
        stats.frames_dropped(),
        stats.frames_replaced,
        stats.frames_skipped,
        stats.commands_applied,
        stats.commands_rejected
    );
    Ok(())
}
