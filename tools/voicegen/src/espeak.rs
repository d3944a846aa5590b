//! A minimal hand-written FFI to libespeak-ng: synthesise a line and collect its audio
//! samples and its phoneme and word events.

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_int, c_short, c_uint, c_void};

/// `espeak_AUDIO_OUTPUT::AUDIO_OUTPUT_SYNCHRONOUS`: `espeak_Synth` returns when done.
const AUDIO_OUTPUT_SYNCHRONOUS: c_int = 2;
/// `espeakINITIALIZE_PHONEME_EVENTS`: emit `espeakEVENT_PHONEME` events.
const INITIALIZE_PHONEME_EVENTS: c_int = 0x0001;
/// `espeakINITIALIZE_PHONEME_IPA`: phoneme events name IPA symbols, not mnemonics.
const INITIALIZE_PHONEME_IPA: c_int = 0x0002;
/// `espeakCHARS_UTF8`.
const CHARS_UTF8: c_uint = 1;
/// `espeakENDPAUSE`: a pause at the end of the text.
const ENDPAUSE: c_uint = 0x1000;
/// `espeak_POSITION_TYPE::POS_CHARACTER`.
const POS_CHARACTER: c_int = 1;

/// `espeakEVENT_LIST_TERMINATED`.
const EVENT_LIST_TERMINATED: c_int = 0;
/// `espeakEVENT_WORD`.
const EVENT_WORD: c_int = 1;
/// `espeakEVENT_PHONEME`.
const EVENT_PHONEME: c_int = 7;

/// `espeak_EVENT` from `speak_lib.h`, field for field.
#[repr(C)]
struct RawEvent {
    kind: c_int,
    unique_identifier: c_uint,
    text_position: c_int,
    length: c_int,
    audio_position: c_int,
    sample: c_int,
    user_data: *mut c_void,
    id: RawEventId,
}

/// The `id` union of `espeak_EVENT`.
#[repr(C)]
union RawEventId {
    number: c_int,
    name: *const c_char,
    string: [u8; 8],
}

type SynthCallback = unsafe extern "C" fn(*mut c_short, c_int, *mut RawEvent) -> c_int;

#[link(name = "espeak-ng")]
unsafe extern "C" {
    fn espeak_Initialize(
        output: c_int,
        buflength: c_int,
        path: *const c_char,
        options: c_int,
    ) -> c_int;
    fn espeak_SetSynthCallback(callback: SynthCallback);
    fn espeak_SetVoiceByName(name: *const c_char) -> c_int;
    fn espeak_Synth(
        text: *const c_void,
        size: usize,
        position: c_uint,
        position_type: c_int,
        end_position: c_uint,
        flags: c_uint,
        unique_identifier: *mut c_uint,
        user_data: *mut c_void,
    ) -> c_int;
    fn espeak_Synchronize() -> c_int;
    fn espeak_Info(path_data: *mut *const c_char) -> *const c_char;
}

/// One event of a synthesised line, at its exact sample.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A phoneme starts; `ipa` is its IPA name as espeak-ng reports it.
    Phoneme { sample: usize, ipa: String },
    /// A word starts; `text_position` is its 1-based character index, `length` its
    /// length in characters.
    Word {
        sample: usize,
        text_position: usize,
        length: usize,
    },
}

/// A synthesised line: mono 16-bit samples at `sample_rate` and its events in order.
#[derive(Debug, Clone)]
pub struct Synthesis {
    /// Samples per second (22050 for espeak-ng's voices).
    pub sample_rate: u32,
    /// The audio, mono.
    pub samples: Vec<i16>,
    /// Phoneme and word events, in the order espeak-ng emitted them.
    pub events: Vec<Event>,
}

#[derive(Default)]
struct Collector {
    samples: Vec<i16>,
    events: Vec<Event>,
}

thread_local! {
    static COLLECTOR: RefCell<Collector> = RefCell::new(Collector::default());
}

/// Receives audio and events from espeak-ng (synchronous mode: on this thread).
unsafe extern "C" fn on_synth(
    wav: *mut c_short,
    numsamples: c_int,
    events: *mut RawEvent,
) -> c_int {
    COLLECTOR.with(|c| {
        let mut c = c.borrow_mut();
        if !wav.is_null() && numsamples > 0 {
            // SAFETY: espeak-ng hands `numsamples` valid samples at `wav`.
            let chunk = unsafe { std::slice::from_raw_parts(wav, numsamples as usize) };
            c.samples.extend_from_slice(chunk);
        }
        let mut ev = events;
        while !ev.is_null() {
            // SAFETY: the list is terminated by an event of type LIST_TERMINATED.
            let e = unsafe { &*ev };
            if e.kind == EVENT_LIST_TERMINATED {
                break;
            }
            let sample = e.sample.max(0) as usize;
            match e.kind {
                EVENT_PHONEME => {
                    // SAFETY: phoneme events use the `string` member of the union.
                    let bytes = unsafe { e.id.string };
                    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
                    let ipa = String::from_utf8_lossy(&bytes[..end]).into_owned();
                    c.events.push(Event::Phoneme { sample, ipa });
                }
                EVENT_WORD => c.events.push(Event::Word {
                    sample,
                    text_position: e.text_position.max(0) as usize,
                    length: e.length.max(0) as usize,
                }),
                _ => {}
            }
            // SAFETY: still inside the terminated list.
            ev = unsafe { ev.add(1) };
        }
    });
    0
}

/// A handle that proves espeak-ng has been initialised in this process.
pub struct Espeak {
    sample_rate: u32,
}

impl Espeak {
    /// Initialises espeak-ng in synchronous mode with IPA phoneme events.
    pub fn new() -> Result<Espeak, String> {
        // SAFETY: plain C call; NULL path selects the default data directory.
        let rate = unsafe {
            espeak_Initialize(
                AUDIO_OUTPUT_SYNCHRONOUS,
                0,
                std::ptr::null(),
                INITIALIZE_PHONEME_EVENTS | INITIALIZE_PHONEME_IPA,
            )
        };
        if rate <= 0 {
            return Err("espeak_Initialize failed (is espeak-ng-data installed?)".into());
        }
        // SAFETY: `on_synth` matches `t_espeak_callback`.
        unsafe { espeak_SetSynthCallback(on_synth) };
        Ok(Espeak {
            sample_rate: rate as u32,
        })
    }

    /// The library's version string, e.g. `1.51`.
    pub fn version(&self) -> String {
        // SAFETY: espeak_Info returns a static NUL-terminated string.
        unsafe { CStr::from_ptr(espeak_Info(std::ptr::null_mut())) }
            .to_string_lossy()
            .into_owned()
    }

    /// Speaks `text` with the voice `voice` (e.g. `en-us`, `es`, `de`).
    pub fn synthesize(&self, voice: &str, text: &str) -> Result<Synthesis, String> {
        let voice_c = CString::new(voice).map_err(|_| format!("voice `{voice}` contains NUL"))?;
        // SAFETY: NUL-terminated string.
        if unsafe { espeak_SetVoiceByName(voice_c.as_ptr()) } != 0 {
            return Err(format!("espeak-ng has no voice `{voice}`"));
        }
        let text_c = CString::new(text).map_err(|_| "text contains NUL".to_string())?;
        COLLECTOR.with(|c| *c.borrow_mut() = Collector::default());
        let bytes = text_c.as_bytes_with_nul();
        // SAFETY: the text buffer outlives the synchronous call.
        let status = unsafe {
            espeak_Synth(
                bytes.as_ptr().cast(),
                bytes.len(),
                0,
                POS_CHARACTER,
                0,
                CHARS_UTF8 | ENDPAUSE,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        };
        if status != 0 {
            return Err(format!("espeak_Synth failed with status {status}"));
        }
        // SAFETY: plain C call.
        unsafe { espeak_Synchronize() };
        let collected = COLLECTOR.with(|c| std::mem::take(&mut *c.borrow_mut()));
        Ok(Synthesis {
            sample_rate: self.sample_rate,
            samples: collected.samples,
            events: collected.events,
        })
    }
}
