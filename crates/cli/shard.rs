//! Which share of a batch this process runs: `--shard K/N`, or a cluster job array's variables.
//!
//! Item `i` (0-based, in the batch's own order) belongs to shard `K` of `N` when
//! `i mod N = K − 1`, so N processes on N machines can share one output folder without
//! two of them writing the same item.

use std::fmt;

use crate::error::CliError;

/// One share of a batch: shard `number` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, from 1 to `count`.
    pub number: u64,
    /// How many shards the batch is split into.
    pub count: u64,
}

/// Where a shard came from, for messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShardSource {
    /// `--shard K/N` on the command line.
    Argument,
    /// Slurm's job-array variables.
    Slurm,
    /// A Kubernetes Indexed Job's `JOB_COMPLETION_INDEX` with `MIEN_SHARDS`.
    Kubernetes,
    /// Nothing asked for a share: the whole batch.
    Whole,
}

impl Shard {
    /// The whole batch: shard 1 of 1.
    pub const WHOLE: Shard = Shard {
        number: 1,
        count: 1,
    };

    /// Parses `K/N` as `--shard` takes it (1 ≤ K ≤ N).
    pub fn parse(text: &str) -> Result<Shard, String> {
        let expected = "expected K/N with 1 <= K <= N, e.g. 2/8";
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| format!("{:?}: {expected}", text))?;
        let parse = |part: &str| part.trim().parse::<u64>().ok();
        match (parse(k), parse(n)) {
            (Some(number), Some(count)) if count >= 1 && (1..=count).contains(&number) => {
                Ok(Shard { number, count })
            }
            _ => Err(format!("{text:?}: {expected}")),
        }
    }

    /// The shard this process runs: `argument` when given, else Slurm's job-array
    /// variables, else a Kubernetes Indexed Job's, else the whole batch.
    pub fn resolve(argument: Option<Shard>) -> Result<(Shard, ShardSource), CliError> {
        Self::resolve_with(argument, |name| std::env::var(name).ok())
    }

    /// [`Shard::resolve`] with the environment read through `var`.
    pub fn resolve_with(
        argument: Option<Shard>,
        var: impl Fn(&str) -> Option<String>,
    ) -> Result<(Shard, ShardSource), CliError> {
        if let Some(shard) = argument {
            return Ok((shard, ShardSource::Argument));
        }
        let number = |name: &str| -> Result<Option<u64>, CliError> {
            match var(name) {
                None => Ok(None),
                Some(text) if text.trim().is_empty() => Ok(None),
                Some(text) => text.trim().parse::<u64>().map(Some).map_err(|_| {
                    CliError::input(format!(
                        "environment variable {name}={text:?}: expected a whole number"
                    ))
                }),
            }
        };
        if let Some(id) = number("SLURM_ARRAY_TASK_ID")? {
            let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let count = number("SLURM_ARRAY_TASK_COUNT")?.ok_or_else(|| {
                CliError::input(
                    "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: \
                     run mien inside an array job (sbatch --array) or give --shard K/N",
                )
            })?;
            let shard = id
                .checked_sub(min)
                .map(|offset| offset + 1)
                .filter(|&k| count >= 1 && k <= count)
                .ok_or_else(|| {
                    CliError::input(format!(
                        "Slurm array task {id} (min {min}, count {count}) is not one of \
                         {count} consecutive tasks: use a contiguous --array range, or give \
                         --shard K/N"
                    ))
                })?;
            return Ok((
                Shard {
                    number: shard,
                    count,
                },
                ShardSource::Slurm,
            ));
        }
        if let Some(index) = number("JOB_COMPLETION_INDEX")? {
            let count = number("MIEN_SHARDS")?.ok_or_else(|| {
                CliError::input(
                    "JOB_COMPLETION_INDEX is set but MIEN_SHARDS is not: set MIEN_SHARDS to \
                     the Indexed Job's completions, or give --shard K/N",
                )
            })?;
            if count == 0 || index >= count {
                return Err(CliError::input(format!(
                    "JOB_COMPLETION_INDEX={index} with MIEN_SHARDS={count}: the index must be \
                     below the shard count"
                )));
            }
            return Ok((
                Shard {
                    number: index + 1,
                    count,
                },
                ShardSource::Kubernetes,
            ));
        }
        Ok((Shard::WHOLE, ShardSource::Whole))
    }

    /// Whether the item at 0-based `index` belongs to this shard.
    pub fn contains(&self, index: usize) -> bool {
        index as u64 % self.count == self.number - 1
    }

    /// Whether this is the whole batch.
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.number, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |name| {
            pairs
                .iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| v.to_string())
        }
    }

    #[test]
    fn parses_k_of_n() {
        assert_eq!(
            Shard::parse("2/8"),
            Ok(Shard {
                number: 2,
                count: 8
            })
        );
        for bad in ["0/3", "4/3", "1/0", "3", "a/b", "", "-1/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn shards_partition_the_items() {
        let shards: Vec<Shard> = (1..=3)
            .map(|k| Shard {
                number: k,
                count: 3,
            })
            .collect();
        for i in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.contains(i)).count(), 1);
        }
        assert!(shards[0].contains(0) && shards[1].contains(1) && shards[2].contains(5));
    }

    #[test]
    fn the_argument_wins_over_the_environment() {
        let vars = [
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        let given = Shard {
            number: 1,
            count: 2,
        };
        assert_eq!(
            Shard::resolve_with(Some(given), env(&vars)).unwrap(),
            (given, ShardSource::Argument)
        );
    }

    #[test]
    fn slurm_arrays_count_from_their_minimum() {
        let vars = [
            ("SLURM_ARRAY_TASK_ID", "7"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        assert_eq!(
            Shard::resolve_with(None, env(&vars)).unwrap(),
            (
                Shard {
                    number: 3,
                    count: 4
                },
                ShardSource::Slurm
            )
        );
        let outside = [
            ("SLURM_ARRAY_TASK_ID", "9"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        assert!(Shard::resolve_with(None, env(&outside)).is_err());
        assert!(Shard::resolve_with(None, env(&[("SLURM_ARRAY_TASK_ID", "1")])).is_err());
    }

    #[test]
    fn kubernetes_indexed_jobs_count_from_zero() {
        let vars = [("JOB_COMPLETION_INDEX", "0"), ("MIEN_SHARDS", "3")];
        assert_eq!(
            Shard::resolve_with(None, env(&vars)).unwrap(),
            (
                Shard {
                    number: 1,
                    count: 3
                },
                ShardSource::Kubernetes
            )
        );
        let over = [("JOB_COMPLETION_INDEX", "3"), ("MIEN_SHARDS", "3")];
        assert!(Shard::resolve_with(None, env(&over)).is_err());
        assert!(Shard::resolve_with(None, env(&[("JOB_COMPLETION_INDEX", "x")])).is_err());
    }

    #[test]
    fn nothing_set_is_the_whole_batch() {
        assert_eq!(
            Shard::resolve_with(None, env(&[])).unwrap(),
            (Shard::WHOLE, ShardSource::Whole)
        );
    }
}
