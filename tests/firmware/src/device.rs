//! The images' plumbing on the MPS2 boards (QEMU `mps2-an386`, Cortex-M4F, and `mps2-an500`,
//! Cortex-M7): semihosting output, timing, the painted stack, and the cost figures.
//!
//! - Timing: the CMSDK APB timer 0 (32-bit, down, on the 25 MHz peripheral clock). Under
//!   `-icount shift=0` QEMU's virtual clock advances 1 ns per instruction, so one tick is 40
//!   instructions; `meas calib` checks that against a loop of a known instruction count. One
//!   interval can be at most 2^32 ticks (171.8 s virtual, 1.7e11 instructions): [`Stopwatch`]
//!   restarts the counter at each start and reports a wrap (the timer's interrupt flag, latched
//!   with the interrupt enabled in the timer and disabled in the NVIC), so a long interval is
//!   flagged, not mis-measured; the study is timed run by run and summed in 64 bits. (Not tried:
//!   DWT CYCCNT, which on a real part would count cycles, not instructions.)
//! - Stack: cortex-m-rt's `paint-stack` fills the stack region (`_stack_end`..`_stack_start`)
//!   with 0xCCCCCCCC before `main`; after the work, the lowest word no longer painted gives the
//!   peak ([`stack_use`]).
use core::fmt::{self, Write};
use core::hint::black_box;
use core::ptr::{addr_of, read_volatile, write_volatile};

use cortex_m_semihosting::hio;

/// A line buffer over semihosting stdout: one SYS_WRITE a line.
pub struct Out {
    stream: Option<hio::HostStream>,
    buf: [u8; 256],
    len: usize,
}

impl Out {
    /// Opens semihosting stdout (output is dropped if that fails).
    pub fn new() -> Out {
        Out {
            stream: hio::hstdout().ok(),
            buf: [0; 256],
            len: 0,
        }
    }

    fn flush(&mut self) {
        if let Some(s) = &mut self.stream {
            let _ = s.write_all(&self.buf[..self.len]);
        }
        self.len = 0;
    }
}

impl Default for Out {
    fn default() -> Self {
        Out::new()
    }
}

impl Write for Out {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            self.buf[self.len] = b;
            self.len += 1;
            if b == b'\n' || self.len == self.buf.len() {
                self.flush();
            }
        }
        Ok(())
    }
}

impl Drop for Out {
    fn drop(&mut self) {
        if self.len > 0 {
            self.flush();
        }
    }
}

// CMSDK APB timer 0 of the MPS2.
const TIMER0_CTRL: *mut u32 = 0x4000_0000 as *mut u32;
const TIMER0_VALUE: *mut u32 = 0x4000_0004 as *mut u32;
const TIMER0_RELOAD: *mut u32 = 0x4000_0008 as *mut u32;
const TIMER0_INTSTATUS: *mut u32 = 0x4000_000c as *mut u32;
/// CTRL: enable (bit 0), interrupt enable (bit 3: sets INTSTATUS at each wrap; the NVIC line
/// stays disabled, so no interrupt is taken).
const CTRL_ENABLE_IRQEN: u32 = 0b1001;

/// One timed interval on timer 0. Starting one restarts the counter: one at a time.
pub struct Stopwatch(());

/// A timed interval: ticks (40 instructions each under `-icount shift=0`), and whether the
/// counter wrapped (the interval was longer than 2^32 ticks: `ticks` is then not the length).
#[derive(Debug, Clone, Copy)]
pub struct Lap {
    /// Ticks counted.
    pub ticks: u32,
    /// The counter passed zero at least once.
    pub wrapped: bool,
}

impl Stopwatch {
    /// Restarts timer 0 from 2^32 - 1 with its wrap flag cleared.
    pub fn start() -> Stopwatch {
        // SAFETY: the MPS2's timer 0 registers; nothing else uses the timer.
        unsafe {
            write_volatile(TIMER0_CTRL, 0);
            write_volatile(TIMER0_RELOAD, u32::MAX);
            write_volatile(TIMER0_VALUE, u32::MAX);
            write_volatile(TIMER0_INTSTATUS, 1);
            write_volatile(TIMER0_CTRL, CTRL_ENABLE_IRQEN);
        }
        Stopwatch(())
    }

    /// Ticks since [`Stopwatch::start`].
    pub fn lap(&self) -> Lap {
        // SAFETY: reads of the timer's value and interrupt status registers.
        let (value, status) =
            unsafe { (read_volatile(TIMER0_VALUE), read_volatile(TIMER0_INTSTATUS)) };
        Lap {
            ticks: u32::MAX - value,
            wrapped: status & 1 != 0,
        }
    }
}

/// `n` iterations of a two-instruction loop (`subs`, `bne`): 2n instructions.
#[inline(never)]
pub fn known_loop(n: u32) {
    // SAFETY: register-only arithmetic.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {0}, {0}, #1",
            "bne 2b",
            inout(reg) n => _,
            options(nomem, nostack),
        );
    }
}

extern "C" {
    static _stack_start: u32;
    static _stack_end: u32;
}

const PAINT: u32 = 0xcccc_cccc;

/// (peak bytes used, bytes of the stack region) from the paint left.
pub fn stack_use() -> (usize, usize) {
    // SAFETY: the linker's symbols bound the stack region, which cortex-m-rt painted;
    // everything between is RAM.
    unsafe {
        let bottom = addr_of!(_stack_end) as usize;
        let top = addr_of!(_stack_start) as usize;
        let mut p = bottom;
        while p < top && read_volatile(p as *const u32) == PAINT {
            p += 4;
        }
        (top - p, top - bottom)
    }
}

/// Prints `meas calib instructions I ticks T`: ticks of a known instruction count.
pub fn calibrate<W: Write>(out: &mut W) {
    const CALIB: u32 = 5_000_000;
    let sw = Stopwatch::start();
    known_loop(CALIB);
    let lap = sw.lap();
    let _ = writeln!(
        out,
        "meas calib instructions {} ticks {}",
        2 * CALIB,
        lap.ticks
    );
}

/// Prints `meas stack_peak_bytes N of M`.
pub fn report_stack<W: Write>(out: &mut W) {
    let (peak, size) = stack_use();
    let _ = writeln!(out, "meas stack_peak_bytes {} of {}", peak, size);
}

/// Ticks of `n` evaluations of `f` on opaque operands.
#[inline(never)]
fn op_ticks<T: Copy, F: Fn(T, T) -> T>(n: u32, a: T, b: T, f: F) -> u32 {
    let sw = Stopwatch::start();
    for _ in 0..n {
        black_box(f(black_box(a), black_box(b)));
    }
    sw.lap().ticks
}

/// Prints `meas op_ticks n N base B name T ...`: what f64 costs here (software routines on the
/// M4F, whose FPU is single precision; instructions on the M7's double-precision FPU) against the
/// f32 instructions and an empty operation, all on opaque operands.
pub fn report_op_costs<W: Write>(out: &mut W) {
    const OPS: u32 = 20_000;
    let base = op_ticks(OPS, 1.1f64, 2.3, |a, _| a);
    let costs: [(&str, u32); 9] = [
        ("f64_add", op_ticks(OPS, 1.1f64, 2.3, |a, b| a + b)),
        ("f64_mul", op_ticks(OPS, 1.1f64, 2.3, |a, b| a * b)),
        ("f64_div", op_ticks(OPS, 1.1f64, 2.3, |a, b| a / b)),
        ("f64_sqrt", op_ticks(OPS, 1.1f64, 2.3, |a, _| libm::sqrt(a))),
        ("f64_sin", op_ticks(OPS, 1.1f64, 2.3, |a, _| libm::sin(a))),
        ("f64_atan2", op_ticks(OPS, 1.1f64, 2.3, libm::atan2)),
        ("f32_add", op_ticks(OPS, 1.1f32, 2.3, |a, b| a + b)),
        ("f32_mul", op_ticks(OPS, 1.1f32, 2.3, |a, b| a * b)),
        ("f32_div", op_ticks(OPS, 1.1f32, 2.3, |a, b| a / b)),
    ];
    let _ = write!(out, "meas op_ticks n {} base {}", OPS, base);
    for (name, t) in costs {
        let _ = write!(out, " {name} {t}");
    }
    let _ = writeln!(out);
}

/// Both images' hard-fault handler: says where, and ends QEMU with failure.
#[cortex_m_rt::exception]
unsafe fn HardFault(ef: &cortex_m_rt::ExceptionFrame) -> ! {
    fatal(format_args!("hardfault pc {:#010x}", ef.pc()))
}

/// Both images' panic handler (the core never panics; this is the last line of defence).
#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    fatal(format_args!("panic {info}"))
}

/// Prints `fatal <what>` and ends QEMU with failure (the images' HardFault and panic handlers).
pub fn fatal(what: fmt::Arguments) -> ! {
    let mut out = Out::new();
    let _ = writeln!(out, "fatal {what}");
    drop(out);
    exit(false)
}

/// Ends QEMU with the status `ok` (semihosting `debug::exit`).
pub fn exit(ok: bool) -> ! {
    use cortex_m_semihosting::debug;
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    #[allow(clippy::empty_loop)]
    loop {}
}
