//! The Expression-Unit model of mien: emotion space, fuzzy memberships, rules
//! and their evaluation into channels, regions and frames.
//!
//! Pure and I/O-free: rule files are parsed from text the caller has read.

mod channel;
mod frame;
mod region;
mod viseme;

pub use channel::{Channel, ChannelInfo, UnknownChannel};
pub use frame::Frame;
pub use region::{Region, RegionSet, UnknownRegion};
pub use viseme::{UnknownViseme, Viseme};
