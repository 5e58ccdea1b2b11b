//! Fuzzing every loader (issue 15, fix 10): the shipped model, scenario, task and catalogue
//! files, mutated (bytes flipped, text cut short, lines and keys deleted or duplicated, values
//! swapped, numbers replaced by extreme ones, random bytes inserted, invalid UTF-8 among them),
//! go through the loader of their kind. No mutant may panic or hang; every refusal names a line
//! of the file it refuses; everything accepted is finite.
//!
//! `fuzz_every_loader` runs ~10³ cases with the suite; `fuzz_every_loader_long` runs 10⁶
//! (`cargo test --release -p modyn --test fuzz_loaders -- --ignored --nocapture`). Each case is
//! a function of its seed alone, so a failure's seed reproduces it: `check_case(SEED)`.

use std::fmt::Debug;
use std::ops::Range;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

use modyn::input::{InputError, SourceFile, builtin, catalogue, model, scenario, task};
use modyn::model::{Chain, Model, Vehicle};

/// The chain scenario shipped in `scenarios/` (for `trttr-demining.toml`; not in `builtin`).
const CHAIN_SCENARIO: (&str, &str, &str) =
    ("scenarios/trttr-free.toml", "trttr-demining.toml", include_str!("../../../scenarios/trttr-free.toml"));

/// A case longer than this is a hang (the slowest loader takes milliseconds in a debug build).
const HANG: Duration = Duration::from_secs(2);

// ---------------------------------------------------------------------------------------------
// randomness: splitmix64, deterministic and dependency-free

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// The seed of case `i`: well mixed, so neighbouring cases share nothing.
fn case_seed(i: u64) -> u64 {
    Rng(i ^ 0x6D6F_6479_6E66_757A).next()
}

// ---------------------------------------------------------------------------------------------
// the files and what loads them

#[derive(Clone, Copy, Debug)]
enum Kind {
    /// A model file; when it loads, the shipped files that depend on it are loaded against it.
    Model,
    /// A vehicle scenario, for the shipped vehicle.
    VehicleScenario,
    /// A chain scenario, for the shipped chain of this file name.
    ChainScenario(&'static str),
    /// A task, for the shipped chain of this file name.
    Task(&'static str),
    Catalogue,
}

struct Target {
    path: String,
    text: &'static str,
    kind: Kind,
}

fn targets() -> Vec<Target> {
    let mut out = vec![Target {
        path: "models/articulated-inspection.toml".into(),
        text: builtin::ARTICULATED_INSPECTION,
        kind: Kind::Model,
    }];
    for (name, text) in builtin::CHAINS {
        out.push(Target { path: format!("models/{name}"), text, kind: Kind::Model });
    }
    for (path, text) in builtin::CASES {
        out.push(Target { path: path.into(), text, kind: Kind::VehicleScenario });
    }
    let (path, chain, text) = CHAIN_SCENARIO;
    out.push(Target { path: path.into(), text, kind: Kind::ChainScenario(chain) });
    for (path, chain, text) in builtin::TASKS {
        out.push(Target { path: path.into(), text, kind: Kind::Task(chain) });
    }
    out.push(Target { path: "catalogues/motors.toml".into(), text: builtin::CATALOGUE, kind: Kind::Catalogue });
    out
}

/// The shipped models the scenarios and tasks are loaded against.
struct Shipped {
    vehicle: Vehicle,
    chains: Vec<(&'static str, Chain)>,
}

impl Shipped {
    fn new() -> Shipped {
        Shipped {
            vehicle: builtin::articulated_inspection(),
            chains: builtin::CHAINS.iter().map(|(name, _)| (*name, builtin::chain(name).unwrap())).collect(),
        }
    }

    fn chain(&self, file: &str) -> &Chain {
        &self.chains.iter().find(|(name, _)| *name == file).expect("a shipped chain").1
    }
}

// ---------------------------------------------------------------------------------------------
// mutations

/// The byte ranges of the lines of `text`, without their `\n`.
fn lines(text: &[u8]) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, &b) in text.iter().enumerate() {
        if b == b'\n' {
            out.push(start..i);
            start = i + 1;
        }
    }
    if start < text.len() {
        out.push(start..text.len());
    }
    out
}

/// The lines that read `key = value`, with the range of the value (a trailing comment left out).
fn key_values(text: &[u8]) -> Vec<(Range<usize>, Range<usize>)> {
    let mut out = Vec::new();
    for line in lines(text) {
        let l = &text[line.clone()];
        let Some(first) = l.iter().position(|b| !b.is_ascii_whitespace()) else { continue };
        if !(l[first].is_ascii_alphabetic() || l[first] == b'_' || l[first] == b'"') {
            continue;
        }
        let Some(eq) = l.iter().position(|&b| b == b'=') else { continue };
        let mut start = eq + 1;
        while start < l.len() && l[start] == b' ' {
            start += 1;
        }
        let (mut end, mut quoted) = (start, false);
        while end < l.len() && (quoted || l[end] != b'#') {
            if l[end] == b'"' {
                quoted = !quoted;
            }
            end += 1;
        }
        while end > start && l[end - 1].is_ascii_whitespace() {
            end -= 1;
        }
        if end > start {
            out.push((line.clone(), line.start + start..line.start + end));
        }
    }
    out
}

/// The ranges of the numbers in `text` (`3`, `-0.5`, `5.43e-4`), roughly: tokens of digits,
/// `.`, `e`, `E`, `_`, `+`, `-` that start with a digit or a sign and a digit.
fn numbers(text: &[u8]) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let starts = text[i].is_ascii_digit()
            || ((text[i] == b'-' || text[i] == b'+') && text.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (text[i - 1].is_ascii_alphanumeric() || b"_.-".contains(&text[i - 1]));
        if starts && !after_word {
            let mut end = i + 1;
            while end < text.len() && (text[end].is_ascii_digit() || b".eE_+-".contains(&text[end])) {
                end += 1;
            }
            out.push(i..end);
            i = end;
        } else {
            i += 1;
        }
    }
    out
}

/// Numbers at and beyond the edges of f64 and i64, and those that are not numbers at all.
fn extreme_numbers() -> Vec<String> {
    let mut out: Vec<String> = [
        "1e308",
        "-1e308",
        "1e-308",
        "0",
        "-0.0",
        "5e-324",
        "1e400",
        "nan",
        "inf",
        "-inf",
        "-nan",
        "-1",
        "9223372036854775808",
        "9223372036854775807",
        "-9223372036854775809",
        "1.7976931348623157e308",
        "4294967296",
        "0.0",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    out.push(format!("1{}", "0".repeat(399)));
    out.push(format!("0.{}1", "0".repeat(398)));
    out
}

/// Values of other types, for a `key = value` line.
fn odd_values() -> Vec<String> {
    [
        "\"\"",
        "\"x\"",
        "true",
        "[]",
        "[1.0, 2.0]",
        "[1.0, 2.0, 3.0, 4.0]",
        "[\"a\", 1]",
        "{}",
        "{ kind = \"sine\" }",
        "\"../../escaped\"",
        "\"a/b\"",
        "1979-05-27T07:32:00Z",
        "\"q1\"",
        "\"z\"",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([format!("\"{}\"", "é".repeat(500))])
    .collect()
}

/// Replaces `range` of `text` by `with`.
fn splice(text: &mut Vec<u8>, range: Range<usize>, with: &[u8]) {
    text.splice(range, with.iter().copied());
}

/// Applies one random mutation to `text` and says which.
fn mutate(rng: &mut Rng, text: &mut Vec<u8>) -> String {
    let op = rng.below(12);
    let ls = lines(text);
    let kvs = key_values(text);
    let nums = numbers(text);
    match op {
        0 if !text.is_empty() => {
            let at = rng.below(text.len());
            let was = text[at];
            text[at] = if rng.below(2) == 0 { was ^ (1 << rng.below(8)) } else { rng.next() as u8 };
            format!("flip byte {at}: 0x{was:02X} -> 0x{:02X}", text[at])
        }
        1 => {
            let at = rng.below(text.len() + 1);
            text.truncate(at);
            format!("truncate at byte {at}")
        }
        2 if !ls.is_empty() => {
            let k = rng.below(ls.len());
            let r = ls[k].clone();
            splice(text, r.start..(r.end + 1).min(text.len()), b"");
            format!("delete line {}", k + 1)
        }
        3 if !kvs.is_empty() => {
            let (line, _) = rng.pick(&kvs).clone();
            let shown = String::from_utf8_lossy(&text[line.clone()]).into_owned();
            splice(text, line.start..(line.end + 1).min(text.len()), b"");
            format!("delete key line `{shown}`")
        }
        4 if kvs.len() >= 2 => {
            let a = rng.below(kvs.len());
            let b = (a + 1 + rng.below(kvs.len() - 1)) % kvs.len();
            let (a, b) = (kvs[a.min(b)].1.clone(), kvs[a.max(b)].1.clone());
            let (va, vb) = (text[a.clone()].to_vec(), text[b.clone()].to_vec());
            splice(text, b.clone(), &va);
            splice(text, a.clone(), &vb);
            format!("swap values `{}` and `{}`", String::from_utf8_lossy(&va), String::from_utf8_lossy(&vb))
        }
        5 | 6 if !nums.is_empty() => {
            let r = rng.pick(&nums).clone();
            let with = rng.pick(&extreme_numbers()).clone();
            let was = String::from_utf8_lossy(&text[r.clone()]).into_owned();
            splice(text, r, with.as_bytes());
            format!("number `{was}` -> `{}`", &with[..with.len().min(24)])
        }
        7 if !ls.is_empty() => {
            let k = rng.below(ls.len());
            let line = text[ls[k].clone()].to_vec();
            let at = ls[rng.below(ls.len())].start;
            let mut with = line.clone();
            with.push(b'\n');
            splice(text, at..at, &with);
            format!("duplicate line {} `{}`", k + 1, String::from_utf8_lossy(&line))
        }
        8 => {
            const SPECIAL: &[u8] = b"\xFF\xFE\xC0\x80\xE2\x00\n\"[]={}#\\'.,\t\r ";
            let n = 1 + rng.below(8);
            let bytes: Vec<u8> =
                (0..n).map(|_| if rng.below(2) == 0 { rng.next() as u8 } else { *rng.pick(SPECIAL) }).collect();
            let at = rng.below(text.len() + 1);
            splice(text, at..at, &bytes);
            format!("insert {bytes:02X?} at byte {at}")
        }
        9 if !kvs.is_empty() => {
            let (_, value) = rng.pick(&kvs).clone();
            let with = rng.pick(&odd_values()).clone();
            let was = String::from_utf8_lossy(&text[value.clone()]).into_owned();
            splice(text, value, with.as_bytes());
            format!("value `{was}` -> `{}`", with.chars().take(24).collect::<String>())
        }
        10 if ls.len() >= 2 => {
            let a = rng.below(ls.len() - 1);
            let (first, second) = (ls[a].clone(), ls[a + 1].clone());
            let (x, y) = (text[first.clone()].to_vec(), text[second.clone()].to_vec());
            splice(text, second, &x);
            splice(text, first, &y);
            format!("swap lines {} and {}", a + 1, a + 2)
        }
        11 if !ls.is_empty() => {
            // a table header or key in the middle of a line, e.g. splitting an array
            let r = ls[rng.below(ls.len())].clone();
            let at = r.start + rng.below(r.len() + 1);
            let with = rng.pick(&["\n[[modules]]\n", "\n[[motor]]\n", "\n[[motions]]\n", "\n", "\nx = 1\n"]);
            splice(text, at..at, with.as_bytes());
            format!("insert {with:?} at byte {at}")
        }
        _ => {
            let at = rng.below(text.len() + 1);
            text.truncate(at);
            format!("truncate at byte {at}")
        }
    }
}

// ---------------------------------------------------------------------------------------------
// the checks

/// The problem with a refusal, if any: it must name a line of the file it refuses (a line of
/// the text, or the one after its last newline) and say something.
fn refusal_problem(e: &InputError, source: &SourceFile) -> Option<String> {
    let loc = &e.location;
    let last = source.text.lines().count() + 1;
    let shown = e.to_string();
    let prefix = format!("{}:{}:{}: ", source.path.display(), loc.line, loc.column);
    if loc.file != source.path {
        Some(format!("the refusal names file {} instead of {}: {shown}", loc.file.display(), source.path.display()))
    } else if !(1..=last).contains(&loc.line) || loc.column == 0 {
        Some(format!(
            "the refusal names line {} column {} of a file of {} lines: {shown}",
            loc.line,
            loc.column,
            last - 1
        ))
    } else if !shown.starts_with(&prefix) {
        Some(format!("the refusal does not start with `{prefix}`: {shown}"))
    } else if e.message.trim().is_empty() {
        Some(format!("the refusal says nothing: {shown}"))
    } else if loc.line_text.chars().count() > 130 {
        Some(format!("the refusal echoes {} characters of its line", loc.line_text.chars().count()))
    } else {
        None
    }
}

/// The problem with something a loader accepted, if any: a NaN or infinite number in it (found
/// in its `Debug` text, outside quoted strings).
fn non_finite(value: &impl Debug) -> Option<String> {
    let text = format!("{value:?}");
    let b = text.as_bytes();
    let (mut i, mut quoted) = (0, false);
    let word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    while i < b.len() {
        match b[i] {
            b'\\' if quoted => i += 1,
            b'"' => quoted = !quoted,
            _ if !quoted && (i == 0 || !word(b[i - 1])) => {
                for bad in ["NaN", "inf"] {
                    let end = i + bad.len();
                    if text[i..].starts_with(bad) && (end == b.len() || !word(b[end])) {
                        let from = (0..=i.saturating_sub(80)).rev().find(|&k| text.is_char_boundary(k)).unwrap_or(0);
                        return Some(format!("accepted with a non-finite number: …{}…", &text[from..end]));
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// A chain accepted must be finite, with unit joint axes.
fn chain_problem(chain: &Chain) -> Option<String> {
    non_finite(chain).or_else(|| {
        chain
            .modules
            .iter()
            .find(|m| (m.axis.norm() - 1.0).abs() > 1e-9)
            .map(|m| format!("accepted module `{}` with axis {:?}, not a unit vector", m.name, m.axis.as_slice()))
    })
}

type Check = Result<(), String>;

fn refused_or(result: Result<impl Debug, InputError>, source: &SourceFile) -> Check {
    match result {
        Err(e) => refusal_problem(&e, source).map_or(Ok(()), Err),
        Ok(v) => non_finite(&v).map_or(Ok(()), Err),
    }
}

/// Loads `bytes` as `target`, and when a mutated model loads, the shipped files that depend on it.
fn load(shipped: &Shipped, target: &Target, bytes: &[u8]) -> Check {
    let source = match SourceFile::from_bytes(&target.path, bytes) {
        Ok(s) => s,
        Err(e) => {
            let lossy = SourceFile::from_text(&target.path, String::from_utf8_lossy(bytes));
            return refusal_problem(&e, &lossy).map_or(Ok(()), Err);
        }
    };
    match target.kind {
        Kind::Model => match model::parse(&source) {
            Err(e) => refusal_problem(&e, &source).map_or(Ok(()), Err),
            Ok((Model::Vehicle(v), _)) => {
                non_finite(&v).map_or(Ok(()), Err)?;
                for (path, text) in builtin::CASES {
                    let case = SourceFile::from_text(path, text);
                    refused_or(scenario::parse(&case, &v), &case).map_err(|e| format!("{path} against it: {e}"))?;
                }
                Ok(())
            }
            Ok((Model::Chain(c), _)) => {
                chain_problem(&c).map_or(Ok(()), Err)?;
                let file = target.path.trim_start_matches("models/");
                for (path, _, text) in builtin::TASKS.into_iter().filter(|(_, chain, _)| *chain == file) {
                    let t = SourceFile::from_text(path, text);
                    refused_or(task::parse(&t, &c), &t).map_err(|e| format!("{path} against it: {e}"))?;
                }
                if CHAIN_SCENARIO.1 == file {
                    let s = SourceFile::from_text(CHAIN_SCENARIO.0, CHAIN_SCENARIO.2);
                    refused_or(scenario::parse_chain(&s, &c), &s)
                        .map_err(|e| format!("{} against it: {e}", CHAIN_SCENARIO.0))?;
                }
                Ok(())
            }
        },
        Kind::VehicleScenario => refused_or(scenario::parse(&source, &shipped.vehicle), &source),
        Kind::ChainScenario(chain) => refused_or(scenario::parse_chain(&source, shipped.chain(chain)), &source),
        Kind::Task(chain) => refused_or(task::parse(&source, shipped.chain(chain)), &source),
        Kind::Catalogue => refused_or(catalogue::parse(&source), &source),
    }
}

/// A case that went wrong: everything needed to reproduce and read it.
struct Failure {
    seed: u64,
    path: String,
    mutations: Vec<String>,
    problem: String,
    mutant: String,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "case seed {:#018x} on {}: {}", self.seed, self.path, self.problem)?;
        for m in &self.mutations {
            writeln!(f, "  mutation: {m}")?;
        }
        let shown: String = self.mutant.chars().take(4000).collect();
        write!(f, "  mutant ({} bytes):\n{shown}", self.mutant.len())
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(a panic without a message)".into())
}

/// Runs the case of `seed`: its target and mutations follow from the seed alone.
fn run_case(shipped: &Shipped, targets: &[Target], seed: u64) -> (Result<(), Failure>, Duration) {
    let mut rng = Rng(seed);
    let target = &targets[rng.below(targets.len())];
    let mut bytes = target.text.as_bytes().to_vec();
    let count = if rng.below(2) == 0 { 1 } else { 2 + rng.below(3) };
    let mutations: Vec<String> = (0..count).map(|_| mutate(&mut rng, &mut bytes)).collect();
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| load(shipped, target, &bytes)));
    let took = start.elapsed();
    let problem = match outcome {
        Ok(Ok(())) if took < HANG => return (Ok(()), took),
        Ok(Ok(())) => format!("took {took:?} (a hang)"),
        Ok(Err(problem)) => problem,
        Err(payload) => format!("panicked: {}", panic_message(payload.as_ref())),
    };
    let mutant = String::from_utf8_lossy(&bytes).into_owned();
    (Err(Failure { seed, path: target.path.clone(), mutations, problem, mutant }), took)
}

/// Reproduces one case by its seed (from a failure's report).
#[allow(dead_code)]
fn check_case(seed: u64) {
    if let (Err(f), _) = run_case(&Shipped::new(), &targets(), seed) {
        panic!("{f}");
    }
}

struct Summary {
    cases: u64,
    failures: Vec<Failure>,
    slowest: (Duration, u64),
}

/// Runs cases 0..cases on `threads` threads (case i on thread i mod threads).
fn fuzz(cases: u64, threads: u64) -> Summary {
    let shipped = Shipped::new();
    let targets = targets();
    // the harness itself: every shipped file loads unmutated
    for t in &targets {
        assert!(load(&shipped, t, t.text.as_bytes()).is_ok(), "{} loads as shipped", t.path);
        let loaded = match t.kind {
            Kind::Model => model::parse(&SourceFile::from_text(&t.path, t.text)).map(|_| ()),
            Kind::VehicleScenario => {
                scenario::parse(&SourceFile::from_text(&t.path, t.text), &shipped.vehicle).map(|_| ())
            }
            Kind::ChainScenario(c) => {
                scenario::parse_chain(&SourceFile::from_text(&t.path, t.text), shipped.chain(c)).map(|_| ())
            }
            Kind::Task(c) => task::parse(&SourceFile::from_text(&t.path, t.text), shipped.chain(c)).map(|_| ()),
            Kind::Catalogue => catalogue::parse(&SourceFile::from_text(&t.path, t.text)).map(|_| ()),
        };
        assert!(loaded.is_ok(), "{} loads as shipped: {loaded:?}", t.path);
    }
    let parts: Vec<Summary> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (shipped, targets) = (&shipped, &targets);
                scope.spawn(move || {
                    let mut part = Summary { cases: 0, failures: Vec::new(), slowest: (Duration::ZERO, 0) };
                    for i in (t..cases).step_by(threads as usize) {
                        let seed = case_seed(i);
                        let (outcome, took) = run_case(shipped, targets, seed);
                        part.cases += 1;
                        if took > part.slowest.0 {
                            part.slowest = (took, seed);
                        }
                        if let Err(f) = outcome {
                            // keep one failure per kind of problem (its first words)
                            let kind = |f: &Failure| f.problem.chars().take(60).collect::<String>();
                            if part.failures.len() < 40 && !part.failures.iter().any(|g| kind(g) == kind(&f)) {
                                part.failures.push(f);
                            }
                        }
                    }
                    part
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("a fuzz thread")).collect()
    });
    let mut all = Summary { cases: 0, failures: Vec::new(), slowest: (Duration::ZERO, 0) };
    for p in parts {
        all.cases += p.cases;
        all.failures.extend(p.failures);
        all.slowest = all.slowest.max(p.slowest);
    }
    all
}

fn assert_clean(summary: &Summary) {
    let shown: Vec<String> = summary.failures.iter().take(20).map(|f| f.to_string()).collect();
    assert!(
        summary.failures.is_empty(),
        "{} kinds of failure in {} cases:\n\n{}",
        summary.failures.len(),
        summary.cases,
        shown.join("\n\n")
    );
}

/// Mutants of every shipped file through every loader, ~10³ cases: no panic, no hang, every
/// refusal at a line, everything accepted finite.
#[test]
fn fuzz_every_loader() {
    let start = Instant::now();
    let summary = fuzz(1000, 2);
    assert_eq!(summary.cases, 1000);
    assert_clean(&summary);
    eprintln!(
        "{} cases in {:?}; slowest {:?} (seed {:#018x})",
        summary.cases,
        start.elapsed(),
        summary.slowest.0,
        summary.slowest.1
    );
}

/// The same, 10⁶ cases on two threads (`cargo test --release -- --ignored`).
#[test]
#[ignore = "long: 10⁶ cases, run with --release -- --ignored"]
fn fuzz_every_loader_long() {
    let start = Instant::now();
    let summary = fuzz(1_000_000, 2);
    println!(
        "fuzz_every_loader_long: {} cases in {:?}, {} failing kinds; slowest case {:?} (seed {:#018x})",
        summary.cases,
        start.elapsed(),
        summary.failures.len(),
        summary.slowest.0,
        summary.slowest.1
    );
    assert_eq!(summary.cases, 1_000_000);
    assert_clean(&summary);
}

/// The mutation operators do what they say.
#[test]
fn mutations_find_lines_keys_and_numbers() {
    let text = b"a = 1\nb = \"x # y\" # note\n[t]\nc = [1.5e-3, -2]\n";
    assert_eq!(lines(text).len(), 4);
    let kvs = key_values(text);
    let values: Vec<&[u8]> = kvs.iter().map(|(_, v)| &text[v.clone()]).collect();
    assert_eq!(values, [&b"1"[..], b"\"x # y\"", b"[1.5e-3, -2]"]);
    let nums: Vec<&[u8]> = numbers(text).into_iter().map(|r| &text[r]).collect();
    assert_eq!(nums, [&b"1"[..], b"1.5e-3", b"-2"]);
    assert!(non_finite(&(1.0, "inf NaN", 2.0)).is_none());
    assert!(non_finite(&(1.0, "inf NaN", f64::NAN)).is_some());
    assert!(non_finite(&(1.0, "info", -0.0)).is_none());
    assert!(non_finite(&vec![f64::NEG_INFINITY]).is_some());
}
