//! Traced arithmetic: [`Sym`] is a number that records what is computed with it. Running one of
//! the numeric engine's algorithms (CRBA, RNEA, the Coriolis recursion, all generic over
//! [`Number`]) on `Sym` inputs inside [`record`] yields a straight-line [`Program`]: the
//! algorithm unrolled for one model, with
//! - constants folded (with `--numeric-params` every model number is a constant, so a joint
//!   axis along z turns most of a rotation's nine entries into 0 and 1 and they vanish),
//! - exact identities applied (x + 0, x · 1, x · 0, −(−x), x − (−y)), which leave every
//!   result equal to the untraced algorithm's to the bit — and, for code emission only
//!   ([`record_simplified`]), the cancellations x − (x − y) = y, (x + y) − x = y,
//!   x + (y − x) = y (a rotation's 1 − (1 − cos q) is cos q), exact in real arithmetic but not
//!   in floating point, and
//! - common subexpressions shared: nodes are hash-consed, so an expression computed twice is one
//!   node.
//!
//! Code generation ([`super::emit`]) writes the program out. Its size grows like the algorithm's
//! operation count (O(n²) for C), where the expanded closed forms grow combinatorially with
//! rotated frames. Hand-written: tracing needs a `Copy` scalar that nalgebra's generic code
//! accepts and whose graph can be read back, which the AD crates (num-dual: values only) and
//! the CAS crates (licence, see the research notes) do not offer.
//!
//! A `Sym` indexes the program being recorded on its thread, so it is meaningful only inside
//! the [`record`] call that made it; using one outside any recording panics (a programmer error).

use std::cell::RefCell;
use std::collections::HashMap;

use super::expr::{Var, VarKind};
use crate::math::spatial::Number;

/// A traced number: a node of the program being recorded on this thread.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(u32);

impl Sym {
    /// The node's index in its program (nodes come after their operands).
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The node at `index` of the program (for walking it; an index past the end names nothing).
    pub fn from_index(index: usize) -> Sym {
        Sym(u32::try_from(index).unwrap_or(u32::MAX))
    }

    /// An input of the program: a parameter, a coordinate, its sine or cosine, or a rate.
    pub fn input(v: Var) -> Sym {
        with(|p| p.push(Node::Input(v)))
    }

    /// 1 / self.
    pub fn recip(self) -> Sym {
        with(|p| p.push(Node::Recip(self)))
    }
}

/// One operation of a [`Program`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A number, by its bits (so that nodes hash); read it with [`Node::constant`].
    Const(u64),
    /// An input.
    Input(Var),
    /// a + b.
    Add(Sym, Sym),
    /// a − b.
    Sub(Sym, Sym),
    /// a · b.
    Mul(Sym, Sym),
    /// −a.
    Neg(Sym),
    /// 1 / a.
    Recip(Sym),
    /// sin a (of anything but a coordinate, whose sine is an input).
    Sin(Sym),
    /// cos a (likewise).
    Cos(Sym),
}

impl Node {
    /// The nodes this one is computed from.
    pub fn operands(self) -> impl Iterator<Item = Sym> {
        let (a, b) = match self {
            Node::Const(_) | Node::Input(_) => (None, None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => (Some(a), Some(b)),
            Node::Neg(a) | Node::Recip(a) | Node::Sin(a) | Node::Cos(a) => (Some(a), None),
        };
        a.into_iter().chain(b)
    }

    /// The value of a constant node.
    pub fn constant(self) -> Option<f64> {
        match self {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }
}

/// A straight-line program: nodes in the order they were computed, each one's operands before
/// it, no node twice.
#[derive(Debug, Clone, Default)]
pub struct Program {
    nodes: Vec<Node>,
    index: HashMap<Node, Sym>,
    /// Whether the real-arithmetic cancellations apply ([`record_simplified`]).
    cancel: bool,
}

impl Program {
    /// The node `s` stands for.
    pub fn node(&self, s: Sym) -> Node {
        self.nodes[s.index()]
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    fn constant(&mut self, x: f64) -> Sym {
        // one zero: −0 and +0 are the same number for everything generated from here
        let x = if x == 0.0 { 0.0 } else { x };
        self.intern(Node::Const(x.to_bits()))
    }

    fn value(&self, s: Sym) -> Option<f64> {
        self.node(s).constant()
    }

    fn is(&self, s: Sym, x: f64) -> bool {
        self.value(s) == Some(x)
    }

    fn intern(&mut self, node: Node) -> Sym {
        if let Some(&s) = self.index.get(&node) {
            return s;
        }
        let s = Sym(u32::try_from(self.nodes.len()).expect("a traced program of over 4 billion nodes"));
        self.nodes.push(node);
        self.index.insert(node, s);
        s
    }

    /// Adds `node` after folding constants and applying exact identities.
    fn push(&mut self, node: Node) -> Sym {
        let negated = |p: &Program, s: Sym| match p.node(s) {
            Node::Neg(a) => Some(a),
            _ => None,
        };
        match node {
            Node::Add(a, b) => match (self.value(a), self.value(b)) {
                (Some(x), Some(y)) => self.constant(x + y),
                (Some(0.0), _) => b,
                (_, Some(0.0)) => a,
                _ => match (negated(self, a), negated(self, b), self.node(a), self.node(b)) {
                    (_, Some(nb), _, _) => self.push(Node::Sub(a, nb)),
                    (Some(na), _, _, _) => self.push(Node::Sub(b, na)),
                    (_, _, _, Node::Sub(y, x)) if self.cancel && x == a => y, // a + (y − a)
                    (_, _, Node::Sub(y, x), _) if self.cancel && x == b => y, // (y − b) + b
                    _ => self.intern(Node::Add(a.min(b), a.max(b))),
                },
            },
            Node::Sub(a, b) => match (self.value(a), self.value(b)) {
                (Some(x), Some(y)) => self.constant(x - y),
                (_, Some(0.0)) => a,
                (Some(0.0), _) => self.push(Node::Neg(b)),
                _ if a == b => self.constant(0.0),
                _ => match (negated(self, b), self.node(a), self.node(b)) {
                    (Some(nb), _, _) => self.push(Node::Add(a, nb)),
                    (_, _, Node::Sub(x, y)) if self.cancel && x == a => y, // a − (a − y)
                    (_, Node::Add(x, y), _) if self.cancel && x == b => y, // (b + y) − b
                    (_, Node::Add(x, y), _) if self.cancel && y == b => x, // (x + b) − b
                    _ => self.intern(Node::Sub(a, b)),
                },
            },
            Node::Mul(a, b) => match (self.value(a), self.value(b)) {
                (Some(x), Some(y)) => self.constant(x * y),
                (Some(0.0), _) | (_, Some(0.0)) => self.constant(0.0),
                (Some(1.0), _) => b,
                (_, Some(1.0)) => a,
                (Some(-1.0), _) => self.push(Node::Neg(b)),
                (_, Some(-1.0)) => self.push(Node::Neg(a)),
                _ => match (negated(self, a), negated(self, b)) {
                    (Some(na), Some(nb)) => self.push(Node::Mul(na, nb)),
                    (Some(na), None) => {
                        let m = self.push(Node::Mul(na, b));
                        self.push(Node::Neg(m))
                    }
                    (None, Some(nb)) => {
                        let m = self.push(Node::Mul(a, nb));
                        self.push(Node::Neg(m))
                    }
                    (None, None) => self.intern(Node::Mul(a.min(b), a.max(b))),
                },
            },
            Node::Neg(a) => match (self.value(a), negated(self, a)) {
                (Some(x), _) => self.constant(-x),
                (_, Some(inner)) => inner,
                _ => self.intern(Node::Neg(a)),
            },
            Node::Recip(a) => match self.value(a) {
                Some(x) => self.constant(1.0 / x),
                None => self.intern(Node::Recip(a)),
            },
            Node::Sin(a) | Node::Cos(a) => {
                let sine = matches!(node, Node::Sin(_));
                match (self.value(a), self.node(a)) {
                    (Some(x), _) => self.constant(if sine { x.sin() } else { x.cos() }),
                    (_, Node::Input(Var { kind: VarKind::Coordinate, index })) => {
                        let kind = if sine { VarKind::Sin } else { VarKind::Cos };
                        self.intern(Node::Input(Var { kind, index }))
                    }
                    _ => self.intern(node),
                }
            }
            Node::Const(bits) => self.constant(f64::from_bits(bits)),
            Node::Input(_) => self.intern(node),
        }
    }
}

thread_local! {
    static RECORDING: RefCell<Option<Program>> = const { RefCell::new(None) };
}

fn with<R>(f: impl FnOnce(&mut Program) -> R) -> R {
    RECORDING.with(|r| f(r.borrow_mut().as_mut().expect("a Sym was used outside trace::record")))
}

/// Ends the recording even if the traced code panics, so that the thread can record again.
struct Recording;

impl Drop for Recording {
    fn drop(&mut self) {
        RECORDING.with(|r| r.borrow_mut().take());
    }
}

/// Runs `f` with a fresh program recording on this thread; returns f's result (which holds the
/// `Sym`s of interest) and the program. Panics if a recording is already running on this thread.
pub fn record<R>(f: impl FnOnce() -> R) -> (R, Program) {
    record_with(false, f)
}

/// [`record`] with the cancellations of real arithmetic as well: shorter code, whose results
/// differ from the untraced algorithm's by rounding (for code emission).
pub fn record_simplified<R>(f: impl FnOnce() -> R) -> (R, Program) {
    record_with(true, f)
}

fn record_with<R>(cancel: bool, f: impl FnOnce() -> R) -> (R, Program) {
    RECORDING.with(|r| {
        let mut slot = r.borrow_mut();
        assert!(slot.is_none(), "trace::record is not reentrant");
        *slot = Some(Program { cancel, ..Program::default() });
    });
    let guard = Recording;
    let out = f();
    let program = RECORDING.with(|r| r.borrow_mut().take()).unwrap_or_default();
    drop(guard);
    (out, program)
}

macro_rules! binary {
    ($op:ident, $method:ident, $assign:ident, $assign_method:ident, $node:ident) => {
        impl std::ops::$op for Sym {
            type Output = Sym;
            fn $method(self, b: Sym) -> Sym {
                with(|p| p.push(Node::$node(self, b)))
            }
        }
        impl std::ops::$assign for Sym {
            fn $assign_method(&mut self, b: Sym) {
                *self = std::ops::$op::$method(*self, b);
            }
        }
    };
}

binary!(Add, add, AddAssign, add_assign, Add);
binary!(Sub, sub, SubAssign, sub_assign, Sub);
binary!(Mul, mul, MulAssign, mul_assign, Mul);

impl std::ops::Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        with(|p| p.push(Node::Neg(self)))
    }
}

impl num_traits::Zero for Sym {
    fn zero() -> Sym {
        with(|p| p.constant(0.0))
    }
    fn is_zero(&self) -> bool {
        with(|p| p.is(*self, 0.0))
    }
}

impl num_traits::One for Sym {
    fn one() -> Sym {
        with(|p| p.constant(1.0))
    }
}

impl Number for Sym {
    fn constant(x: f64) -> Sym {
        with(|p| p.constant(x))
    }
    fn sin_and_cos(self) -> (Sym, Sym) {
        with(|p| (p.push(Node::Sin(self)), p.push(Node::Cos(self))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_fold_identities_apply_and_equal_expressions_are_one_node() {
        let ((a, b, c, d, e, s), p) = record(|| {
            let x = Sym::input(Var::q(0));
            let y = Sym::input(Var::param(0));
            let two = Sym::constant(2.0);
            let a = (x * y + Sym::constant(0.0)) * Sym::constant(1.0);
            let b = y * x; // commutes to the same node
            let c = two * Sym::constant(3.0) - Sym::constant(6.0);
            let d = x - (-y); // x + y
            let e = -(-x) * Sym::constant(-1.0); // −x
            let (s, _) = x.sin_and_cos(); // the input sin q0
            (a, b, c, d, e, s)
        });
        assert_eq!(a, b);
        assert_eq!(p.node(c).constant(), Some(0.0));
        assert!(matches!(p.node(d), Node::Add(..)));
        assert!(matches!(p.node(e), Node::Neg(n) if p.node(n) == Node::Input(Var::q(0))));
        assert_eq!(p.node(s), Node::Input(Var::sin(0)));
        // x, y, 2, 0, x·y, 1, 3, 6, −y, x + y, −x, −1, sin q0, cos q0: nothing twice
        let nodes: std::collections::HashSet<Node> = (0..p.len()).map(|k| p.node(Sym(k as u32))).collect();
        assert_eq!(nodes.len(), p.len());
        assert_eq!(p.len(), 14);
    }

    /// 1 − (1 − cos q) is cos q (fix 11), and the other cancellations of a sum by its part.
    #[test]
    fn a_sum_less_its_part_is_the_other_part() {
        let ((folded, c, x, y, sums), _) = record_simplified(|| {
            let (x, y) = (Sym::input(Var::q(0)), Sym::input(Var::param(0)));
            let one = Sym::constant(1.0);
            let (_, c) = x.sin_and_cos();
            let folded = one - (one - c);
            let sums = [(x + y) - x, (y + x) - x, x + (y - x), (y - x) + x];
            (folded, c, x, y, sums)
        });
        assert_eq!(folded, c);
        assert_eq!(sums, [y, y, y, y]);
        assert_ne!(x, y);
        // a plain recording keeps them: its results are the algorithm's to the bit
        let ((folded, c), _) = record(|| {
            let (_, c) = Sym::input(Var::q(0)).sin_and_cos();
            (Sym::constant(1.0) - (Sym::constant(1.0) - c), c)
        });
        assert_ne!(folded, c);
    }

    #[test]
    fn a_panicking_trace_leaves_the_thread_able_to_record() {
        let caught = std::panic::catch_unwind(|| record(|| panic!("inside")));
        assert!(caught.is_err());
        let (x, p) = record(|| Sym::constant(4.0));
        assert_eq!(p.node(x).constant(), Some(4.0));
    }
}
