//! Inverse dynamics compiled for one chain: RNEA traced once ([`crate::symbolic::trace`])
//! with the model's numbers folded in, then run as a register tape over blocks of samples.
//!
//! Folding the constants removes most of the generic algorithm's work. A joint axis along z
//! makes most entries of its rotation 0 or 1, and a body's inertia about the joint is one
//! number, not a product formed at every call. For `trttr-demining`, τ takes 184 operations,
//! where the generic RNEA executes about 3700 instructions; fusing each product used once into
//! the sum that consumes it (a·b + c, a·b − c, c − a·b, the product rounded first) leaves 130
//! instructions. The tape runs each on [`LANES`] samples at once, structure-of-arrays, a loop
//! the compiler vectorises (with AVX when the CPU has it: `multiversion` dispatches at run time). This is
//! the design of CasADi's SX virtual machine, applied across samples. It suits the many-sample
//! jobs: inverse dynamics along a task, sizing, arrangement search.
//!
//! The arithmetic is RNEA's own, operation for operation. Folding evaluates in f64 what the
//! engine would, and the identities it applies (x + 0, x · 1, x · 0, −(−x), x − (−y), operand
//! order of + and ·) are exact. The joints' sines and cosines are `trig::sin_cos`, as in RNEA. So τ
//! equals [`rnea`] to the last bit, up to the sign of a zero, and a test holds it to `==`.
//!
//! Hand-written: the tape is the traced program itself, and no crate evaluates such a graph
//! across samples.

use super::trace::{Node, Sym, record};
use super::{Var, VarKind};
use crate::dynamics::chain::{Workspace, rnea};
use crate::model::{Chain, ChainModel};

/// Samples evaluated together: the width of every register.
pub const LANES: usize = 16;

/// [`InverseTape::execute`], compiled also for AVX (four lanes per instruction instead of SSE2's
/// two) and dispatched at run time by `multiversion`. Still separate multiplies and adds (Rust
/// never fuses them), so both copies give the same bits.
#[multiversion::multiversion(targets("x86_64+avx"))]
fn execute_dispatched(tape: &mut InverseTape) {
    tape.execute();
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Op {
    Add,
    Sub,
    Mul,
    /// a · b + c.
    MulAdd,
    /// a · b − c.
    MulSub,
    /// c − a · b.
    SubMul,
    Neg,
    Recip,
    Sin,
    Cos,
}

/// dst = op(a, b, c); operands an operation does not have repeat `a`. The fused forms round
/// the product before the sum, exactly as the separate operations do.
#[derive(Debug, Clone, Copy)]
struct Instruction {
    op: Op,
    dst: u32,
    a: u32,
    b: u32,
    c: u32,
}

/// Coordinate i's inputs are registers 5i … 5i + 4: q, q̇, q̈, sin q, cos q (loaded whether or
/// not τ reads them, so that loading does not branch).
const INPUTS: usize = 5;

/// The register of an input.
fn input_register(v: Var) -> usize {
    let offset = match v.kind {
        VarKind::Coordinate => 0,
        VarKind::Rate => 1,
        VarKind::Acceleration => 2,
        VarKind::Sin => 3,
        VarKind::Cos => 4,
        VarKind::Param => unreachable!("every parameter is folded in"),
    };
    INPUTS * v.index as usize + offset
}

/// τ = RNEA(q, q̇, q̈) of one chain as a register tape (see the module docs).
#[derive(Debug, Clone)]
pub struct InverseTape {
    n: usize,
    /// Per coordinate, whether τ needs sin q and cos q.
    trig: Vec<bool>,
    code: Vec<Instruction>,
    outputs: Vec<u32>,
    regs: Vec<[f64; LANES]>,
}

impl InverseTape {
    /// Traces RNEA on `chain` with its numbers folded in and allocates the registers.
    pub fn new(chain: &Chain) -> InverseTape {
        let n = chain.dof();
        let (tau, program) = record(|| {
            let model = ChainModel::<Sym>::compile(chain);
            let mut ws = Workspace::new(&model);
            let input = |f: fn(usize) -> Var| -> Vec<Sym> { (0..n).map(|i| Sym::input(f(i))).collect() };
            let (q, qd, qdd) = (input(Var::q), input(Var::qd), input(Var::qdd));
            rnea(&model, &mut ws, &q, &qd, &qdd).iter().copied().collect::<Vec<Sym>>()
        });
        let node = |k: usize| program.node(Sym::from_index(k));
        let leaf = |k: usize| matches!(node(k), Node::Const(_) | Node::Input(_));
        // uses of every node τ needs, by such nodes and by τ itself
        let mut uses = vec![0u32; program.len()];
        let mut stack: Vec<Sym> = tau.clone();
        while let Some(s) = stack.pop() {
            uses[s.index()] += 1;
            if uses[s.index()] == 1 {
                stack.extend(program.node(s).operands());
            }
        }
        // a product used once, by a sum or difference, is fused into it
        let fusable = |s: Sym| matches!(program.node(s), Node::Mul(..)) && uses[s.index()] == 1 && !tau.contains(&s);
        let mut fused = vec![false; program.len()];
        // each instruction as (op, dst node, operand nodes a, b, c)
        let mut plan: Vec<(Op, usize, [Sym; 3])> = Vec::new();
        for k in (0..program.len()).filter(|&k| uses[k] > 0 && !leaf(k)) {
            let factors = |m: Sym| match program.node(m) {
                Node::Mul(x, y) => (x, y),
                _ => unreachable!("only products are fused"),
            };
            let (op, ops) = match node(k) {
                Node::Add(a, b) if fusable(b) || fusable(a) => {
                    let (m, other) = if fusable(b) { (b, a) } else { (a, b) };
                    fused[m.index()] = true;
                    let (x, y) = factors(m);
                    (Op::MulAdd, [x, y, other])
                }
                Node::Sub(a, b) if fusable(a) => {
                    fused[a.index()] = true;
                    let (x, y) = factors(a);
                    (Op::MulSub, [x, y, b])
                }
                Node::Sub(a, b) if fusable(b) => {
                    fused[b.index()] = true;
                    let (x, y) = factors(b);
                    (Op::SubMul, [x, y, a])
                }
                Node::Add(a, b) => (Op::Add, [a, b, a]),
                Node::Sub(a, b) => (Op::Sub, [a, b, a]),
                Node::Mul(a, b) => (Op::Mul, [a, b, a]),
                Node::Neg(a) => (Op::Neg, [a; 3]),
                Node::Recip(a) => (Op::Recip, [a; 3]),
                Node::Sin(a) => (Op::Sin, [a; 3]),
                Node::Cos(a) => (Op::Cos, [a; 3]),
                Node::Const(_) | Node::Input(_) => unreachable!("leaves are filtered out"),
            };
            plan.push((op, k, ops));
        }
        // a fused product was planned before its consumer marked it: drop it from the plan
        plan.retain(|&(_, k, _)| !fused[k]);
        // the last instruction reading each node (τ lives to the end)
        let mut last_read = vec![0usize; program.len()];
        for (i, (_, _, ops)) in plan.iter().enumerate() {
            for s in ops {
                last_read[s.index()] = i;
            }
        }
        for t in &tau {
            last_read[t.index()] = usize::MAX;
        }
        // registers: the inputs', then the constants', then temporaries reused after their last read
        let mut regs: Vec<[f64; LANES]> = vec![[0.0; LANES]; INPUTS * n];
        let mut reg_of = vec![u32::MAX; program.len()];
        let take = |regs: &mut Vec<[f64; LANES]>, value: f64| {
            regs.push([value; LANES]);
            (regs.len() - 1) as u32
        };
        let mut trig = vec![false; n];
        for k in (0..program.len()).filter(|&k| uses[k] > 0 && leaf(k)) {
            reg_of[k] = match node(k) {
                Node::Input(v) => {
                    trig[v.index as usize] |= matches!(v.kind, VarKind::Sin | VarKind::Cos);
                    input_register(v) as u32
                }
                constant => take(&mut regs, constant.constant().unwrap_or(0.0)),
            };
        }
        let mut free: Vec<u32> = Vec::new();
        let mut code = Vec::with_capacity(plan.len());
        for (i, &(op, k, ops)) in plan.iter().enumerate() {
            // dst is taken before the operands are freed: no instruction writes what it reads
            let dst = free.pop().unwrap_or_else(|| take(&mut regs, 0.0));
            reg_of[k] = dst;
            let [a, b, c] = ops.map(|s| reg_of[s.index()]);
            code.push(Instruction { op, dst, a, b, c });
            for s in ops {
                let r = reg_of[s.index()];
                if !leaf(s.index()) && last_read[s.index()] == i && !free.contains(&r) {
                    free.push(r);
                }
            }
        }
        let outputs = tau.iter().map(|t| reg_of[t.index()]).collect();
        InverseTape { n, trig, code, outputs, regs }
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Number of operations per sample.
    pub fn len(&self) -> usize {
        self.code.len()
    }

    /// Whether τ needs no arithmetic (every τ_i a constant).
    pub fn is_empty(&self) -> bool {
        self.code.is_empty()
    }

    /// Puts sample (q, q̇, q̈) in lane `lane` of the next [`InverseTape::run`].
    #[inline]
    pub fn set(&mut self, lane: usize, q: &[f64], qd: &[f64], qdd: &[f64]) {
        for i in 0..self.n {
            self.set_coordinate(lane, i, q[i], qd[i], qdd[i]);
        }
    }

    /// Puts coordinate i's q, q̇, q̈ in lane `lane` of the next [`InverseTape::run`].
    #[inline]
    pub fn set_coordinate(&mut self, lane: usize, i: usize, q: f64, qd: f64, qdd: f64) {
        let regs = &mut self.regs[INPUTS * i..INPUTS * (i + 1)];
        regs[0][lane] = q;
        regs[1][lane] = qd;
        regs[2][lane] = qdd;
        if self.trig[i] {
            let (s, c) = crate::math::spatial::Number::sin_and_cos(q); // as rnea's joints
            regs[3][lane] = s;
            regs[4][lane] = c;
        }
    }

    /// Runs the tape on every lane and writes τ of lanes 0..rows into the rows of `tau`
    /// (`tau[k n + i]`: module i, lane k) [N | N·m]. Panics if `tau` has fewer than rows · n
    /// values or rows > [`LANES`].
    pub fn run(&mut self, rows: usize, tau: &mut [f64]) {
        execute_dispatched(self);
        self.write(rows, tau);
    }

    /// The instructions, on every lane. Each arm reads only the registers its operation uses
    /// (10 % fewer instructions than reading three for every one): the run is bound by moving
    /// registers more than by the arithmetic.
    #[inline(always)]
    fn execute(&mut self) {
        let regs = &mut self.regs;
        for ins in &self.code {
            let r = |k: u32| regs[k as usize];
            let out = match ins.op {
                Op::Add => lanes2(r(ins.a), r(ins.b), |a, b| a + b),
                Op::Sub => lanes2(r(ins.a), r(ins.b), |a, b| a - b),
                Op::Mul => lanes2(r(ins.a), r(ins.b), |a, b| a * b),
                Op::MulAdd => lanes3(r(ins.a), r(ins.b), r(ins.c), |a, b, c| a * b + c),
                Op::MulSub => lanes3(r(ins.a), r(ins.b), r(ins.c), |a, b, c| a * b - c),
                Op::SubMul => lanes3(r(ins.a), r(ins.b), r(ins.c), |a, b, c| c - a * b),
                Op::Neg => r(ins.a).map(|x| -x),
                Op::Recip => r(ins.a).map(|x| 1.0 / x),
                Op::Sin => r(ins.a).map(f64::sin),
                Op::Cos => r(ins.a).map(f64::cos),
            };
            regs[ins.dst as usize] = out;
        }
    }

    /// τ of lanes 0..rows into the rows of `tau`.
    fn write(&self, rows: usize, tau: &mut [f64]) {
        let n = self.dof();
        for (lane, row) in tau[..rows * n].chunks_exact_mut(n).enumerate() {
            for (t, &r) in row.iter_mut().zip(&self.outputs) {
                *t = self.regs[r as usize][lane];
            }
        }
    }

    /// τ at every sample: `q`, `qd`, `qdd` and `tau` hold one row of n values per sample.
    /// Panics if their lengths differ or are not a multiple of n.
    pub fn forces(&mut self, q: &[f64], qd: &[f64], qdd: &[f64], tau: &mut [f64]) {
        let n = self.dof();
        assert!(
            q.len().is_multiple_of(n.max(1)) && [qd.len(), qdd.len(), tau.len()].iter().all(|&l| l == q.len()),
            "expected q, qd, qdd and tau of one length, a multiple of {n}"
        );
        let block = LANES * n;
        for (start, tau_block) in (0..q.len()).step_by(block.max(1)).zip(tau.chunks_mut(block.max(1))) {
            let rows = tau_block.len() / n.max(1);
            for lane in 0..rows {
                let at = start + lane * n;
                self.set(lane, &q[at..at + n], &qd[at..at + n], &qdd[at..at + n]);
            }
            self.run(rows, tau_block);
        }
    }
}

/// f(a, b) lane by lane.
#[inline(always)]
fn lanes2(a: [f64; LANES], b: [f64; LANES], f: impl Fn(f64, f64) -> f64) -> [f64; LANES] {
    std::array::from_fn(|s| f(a[s], b[s]))
}

/// f(a, b, c) lane by lane.
#[inline(always)]
fn lanes3(a: [f64; LANES], b: [f64; LANES], c: [f64; LANES], f: impl Fn(f64, f64, f64) -> f64) -> [f64; LANES] {
    std::array::from_fn(|s| f(a[s], b[s], c[s]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::model::load;
    use crate::model::Model;
    use crate::samples::{SplitMix64, serial_chain};

    fn shipped(name: &str) -> Chain {
        let path =
            std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join(format!("models/{name}.toml"));
        match load(&path).unwrap().0 {
            Model::Chain(c) => c,
            Model::Vehicle(_) => panic!("{name} is a chain"),
        }
    }

    /// The tape does RNEA's operations (see the module docs), so τ is equal, not close.
    #[test]
    fn the_tape_equals_rnea_to_the_bit() {
        let chains = ["trttr-demining", "trttr", "trttrr", "r6", "six-module", "pendulum", "lift"]
            .map(shipped)
            .into_iter()
            .chain([serial_chain(9)]);
        for chain in chains {
            let n = chain.dof();
            let mut tape = InverseTape::new(&chain);
            let model = ChainModel::compile(&chain);
            let mut ws = Workspace::new(&model);
            let mut rng = SplitMix64(7);
            let samples = 2 * LANES + 3; // two full blocks and a partial one
            let mut draw = |scale: f64| (0..samples * n).map(|_| scale * rng.sym()).collect::<Vec<f64>>();
            let (q, qd, qdd) = (draw(3.0), draw(2.0), draw(5.0));
            let mut tau = vec![f64::NAN; samples * n];
            tape.forces(&q, &qd, &qdd, &mut tau);
            for k in 0..samples {
                let row = k * n..(k + 1) * n;
                let want = rnea(&model, &mut ws, &q[row.clone()], &qd[row.clone()], &qdd[row.clone()]);
                assert_eq!(&tau[row], want.as_slice(), "{} sample {k}", chain.name);
            }
        }
    }

    #[test]
    fn folding_leaves_a_short_tape() {
        // trttr-demining's axes are coordinate axes: most of the generic algorithm folds away
        let tape = InverseTape::new(&shipped("trttr-demining"));
        assert!(tape.len() < 250, "{} operations", tape.len());
        assert!(tape.regs.len() < 200, "{} registers", tape.regs.len());
    }
}
