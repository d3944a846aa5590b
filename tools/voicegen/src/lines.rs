//! The demo lines: file name, espeak-ng voice and text.

/// One demo line to synthesise.
pub struct Line {
    /// File stem under `assets/voices/`.
    pub name: &'static str,
    /// The espeak-ng voice (language) that speaks it.
    pub voice: &'static str,
    /// What is said.
    pub text: &'static str,
}

/// Every demo line, in the order they are generated.
pub const LINES: &[Line] = &[
    Line {
        name: "en_greeting",
        voice: "en-us",
        text: "Hello! My name is Mia. Welcome to our village.",
    },
    Line {
        name: "en_bread",
        voice: "en-us",
        text: "Would you like to buy some fresh bread?",
    },
    Line {
        name: "es_greeting",
        voice: "es",
        text: "¡Hola! Me llamo Mia. Bienvenido a nuestro pueblo.",
    },
    Line {
        name: "de_bread",
        voice: "de",
        text: "Guten Morgen! Möchtest du frisches Brot kaufen?",
    },
    Line {
        name: "fr_greeting",
        voice: "fr",
        text: "Bonjour ! Tu veux du pain frais ?",
    },
];
