//! What this CPU can run: the [`InstructionSet`]s the lanes are compiled
//! for, and [`Cpu`], the proof that the CPU has one.
//!
//! Code compiled for an instruction set (`#[target_feature]`) may only run
//! on a CPU that has it; running it elsewhere is undefined behaviour. So the
//! only way into such code is [`Cpu::run`], and the only ways to make a
//! [`Cpu`] are detection ([`Cpu::detect`]) and narrowing one
//! ([`Cpu::narrowed`], [`Cpu::baseline`]): its field is private, so safe
//! code cannot claim an instruction set the CPU lacks. An
//! [`InstructionSet`] on its own is only a name, a choice to narrow to.

use super::{Backend, Native};

/// The instruction sets the renderer's lanes can be compiled for, narrowest
/// first. Every one computes the same bits; wider ones are faster.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InstructionSet {
    /// The architecture's baseline: SSE2 on x86-64, arrays elsewhere.
    Baseline,
    /// AVX2 (x86-64): one 256-bit register per eight lanes.
    Avx2,
    /// AVX-512 (x86-64: F, VL, BW, DQ): the same 256-bit lanes, compiled with
    /// the AVX-512 encodings (mask registers, broadcast operands, 32 vector
    /// registers), and sixteen-lane registers for Phong shading.
    Avx512,
}

impl InstructionSet {
    /// Every instruction set, narrowest first.
    pub const ALL: [InstructionSet; 3] = [
        InstructionSet::Baseline,
        InstructionSet::Avx2,
        InstructionSet::Avx512,
    ];

    /// Its lower-case name: `baseline`, `avx2` or `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            InstructionSet::Baseline => "baseline",
            InstructionSet::Avx2 => "avx2",
            InstructionSet::Avx512 => "avx512",
        }
    }
}

/// An instruction set this CPU has. Made only by detection and narrowing,
/// never from a bare [`InstructionSet`], so holding one proves that code
/// compiled for it may run here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Cpu {
    isa: InstructionSet,
}

impl Cpu {
    /// The widest instruction set this CPU has, detected at run time.
    pub fn detect() -> Cpu {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("bmi1") && has!("bmi2") && has!("lzcnt") && has!("popcnt") {
                if has!("avx512f") && has!("avx512vl") && has!("avx512bw") && has!("avx512dq") {
                    return Cpu {
                        isa: InstructionSet::Avx512,
                    };
                }
                return Cpu {
                    isa: InstructionSet::Avx2,
                };
            }
        }
        Cpu::baseline()
    }

    /// The architecture's baseline, which every CPU of it has.
    pub fn baseline() -> Cpu {
        Cpu {
            isa: InstructionSet::Baseline,
        }
    }

    /// `isa` where this CPU has it, else this CPU's own (the narrower of the two).
    pub fn narrowed(self, isa: InstructionSet) -> Cpu {
        Cpu {
            isa: self.isa.min(isa),
        }
    }

    /// This CPU's instruction set `isa`, or `None` where it lacks it.
    pub fn with(isa: InstructionSet) -> Option<Cpu> {
        let best = Cpu::detect();
        (isa <= best.isa).then_some(Cpu { isa })
    }

    /// Every instruction set this CPU has, narrowest first.
    pub fn available() -> impl Iterator<Item = Cpu> {
        let best = Cpu::detect().isa;
        InstructionSet::ALL
            .into_iter()
            .filter(move |&isa| isa <= best)
            .map(|isa| Cpu { isa })
    }

    /// Its instruction set.
    pub fn isa(self) -> InstructionSet {
        self.isa
    }

    /// Runs `job` on this CPU's lanes, with sixteen-lane registers for `W`
    /// where the CPU has AVX-512: one of the two places code compiled for
    /// an instruction set is entered.
    #[inline]
    pub(crate) fn run<J: OnLanes>(self, job: J) -> J::Output {
        match self.isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `self` proves the CPU has AVX-512 F/VL/BW/DQ and AVX2,
            // BMI1/2, LZCNT and POPCNT (only detection makes a Cpu).
            InstructionSet::Avx512 => unsafe { x86::avx512(job) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `self` proves the CPU has AVX2, BMI1/2, LZCNT and POPCNT.
            InstructionSet::Avx2 => unsafe { x86::avx2(job) },
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 | InstructionSet::Avx512 => job.run::<Native, Native>(),
            InstructionSet::Baseline => job.run::<Native, Native>(),
        }
    }

    /// Runs `job` on this CPU's eight-lane registers (`W` is `S`): the
    /// AVX2 compilation serves AVX-512 CPUs too, so the job is compiled
    /// twice, not three times. The other place code compiled for an
    /// instruction set is entered.
    #[inline]
    pub(crate) fn run8<J: OnLanes>(self, job: J) -> J::Output {
        match self.isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `self` proves the CPU has AVX2, BMI1/2, LZCNT and POPCNT
            // (AVX-512 CPUs have them too).
            InstructionSet::Avx2 | InstructionSet::Avx512 => unsafe { x86::avx2(job) },
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 | InstructionSet::Avx512 => job.run::<Native, Native>(),
            InstructionSet::Baseline => job.run::<Native, Native>(),
        }
    }
}

/// Work on the lanes, for [`Cpu::run`] and [`Cpu::run8`]: `S` is the
/// eight-lane backend (the scan converter's and the point stages'), `W`
/// the widest (Phong shading's sixteen lanes on AVX-512).
pub(crate) trait OnLanes {
    /// What the job gives back.
    type Output;
    /// The job, on backends `S` and `W`. Implementations are
    /// `#[inline(always)]`, so that they are compiled inside the function
    /// that enables the instruction set.
    fn run<S: Backend, W: Backend>(self) -> Self::Output;
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::OnLanes;
    use crate::lanes::{Avx, Avx512Wide};

    /// `job` compiled for AVX2.
    ///
    /// # Safety
    /// The CPU must have AVX2, BMI1, BMI2, LZCNT and POPCNT.
    #[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
    pub(super) unsafe fn avx2<J: OnLanes>(job: J) -> J::Output {
        job.run::<Avx, Avx>()
    }

    /// `job` compiled for AVX-512.
    ///
    /// # Safety
    /// The CPU must have AVX-512 F, VL, BW and DQ and everything [`avx2`]
    /// needs.
    #[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt,avx512f,avx512vl,avx512bw,avx512dq")]
    pub(super) unsafe fn avx512<J: OnLanes>(job: J) -> J::Output {
        job.run::<Avx, Avx512Wide>()
    }
}
