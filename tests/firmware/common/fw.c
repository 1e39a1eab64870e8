/* Harness implementation: SysTick instruction counting, stack painting, checks. */
#include "fw.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_CSR_ENABLE_CPUCLK 5u          /* ENABLE | CLKSOURCE=processor, no interrupt */
#define SYST_CSR_COUNTFLAG (1u << 16)
#define SYST_MASK 0x00FFFFFFu

/* ------------------------------------------------------------------ calibration functions */
__attribute__((naked, noinline)) void fw_nop0(void)
{
    __asm volatile("bx lr");
}
__attribute__((naked, noinline)) void fw_nop1000(void)
{
    /* .rept keeps the count exact regardless of the compiler */
    __asm volatile(".rept 1000\n\tnop\n\t.endr\n\tbx lr");
}

/* ------------------------------------------------------------------ SysTick */
static uint32_t t_begin;
static uint32_t overhead_ticks;
static uint32_t ticks_per_1000 = 1000;
static int calibrated, calibrating;

static void systick_start(void)
{
    if ((SYST_CSR & SYST_CSR_ENABLE_CPUCLK) != SYST_CSR_ENABLE_CPUCLK ||
        SYST_RVR != SYST_MASK) {
        SYST_CSR = 0;
        SYST_RVR = SYST_MASK;
        SYST_CVR = 0; /* any write clears the counter; it reloads from RVR */
        SYST_CSR = SYST_CSR_ENABLE_CPUCLK;
    }
}

/* Ticks from b to now, modulo 2^24; 0xFFFFFFFF if the counter surely wrapped more than once
 * (COUNTFLAG set although the counter is not past its start value). */
static inline uint32_t ticks_between(uint32_t b, uint32_t now, uint32_t csr)
{
    if ((csr & SYST_CSR_COUNTFLAG) && now <= b)
        return 0xFFFFFFFFu;
    return (b - now) & SYST_MASK;
}

/* The region measured runs from the CVR read here to the CVR read in fw_icount_end(); the
 * code around those reads is the same for calibration and for callers, so the calibrated
 * overhead of an empty begin/end pair is exactly what fw_icount_end() subtracts. */
__attribute__((noinline)) void fw_icount_begin(void)
{
    if (!calibrated && !calibrating)
        fw_icount_init();
    /* The start value first, then the read that clears COUNTFLAG: a reload between the two reads
     * is then one wrap the modulo in ticks_between() accounts for. The other order (and the other
     * order in fw_icount_end) let a reload between the two reads leave the flag set beside a value
     * that had not passed the start, and an ordinary call read as "wrapped more than once"
     * (0xFFFFFFFF). */
    t_begin = SYST_CVR;
    (void)SYST_CSR;
}

__attribute__((noinline)) uint32_t fw_icount_end(void)
{
    /* The flag first, then the value (the mirror of fw_icount_begin): a reload between the two
     * reads leaves the value past the start and is one wrap for the modulo. */
    uint32_t csr = SYST_CSR;
    uint32_t now = SYST_CVR;
    uint32_t t = ticks_between(t_begin, now, csr);
    if (!calibrated || t == 0xFFFFFFFFu)
        return t; /* raw ticks while calibrating */
    t = t > overhead_ticks ? t - overhead_ticks : 0;
    return (uint32_t)(((uint64_t)t * 1000u + ticks_per_1000 / 2) / ticks_per_1000);
}

__attribute__((noinline)) uint32_t fw_icount_end_ticks(void)
{
    uint32_t csr = SYST_CSR; /* as in fw_icount_end */
    uint32_t now = SYST_CVR;
    return ticks_between(t_begin, now, csr);
}

static uint32_t min_u32(uint32_t a, uint32_t b) { return a < b ? a : b; }

void fw_icount_init(void)
{
    uint32_t t_empty = 0xFFFFFFFFu, t0 = 0xFFFFFFFFu, t1000 = 0xFFFFFFFFu, t;
    systick_start();
    calibrating = 1;
    calibrated = 0;
    /* Deterministic under -icount; the minimum of three runs costs nothing and guards
     * against a stray first run. */
    for (int i = 0; i < 3; i++) {
        fw_icount_begin();
        t = fw_icount_end();
        t_empty = min_u32(t_empty, t);
        fw_icount_begin();
        fw_nop0();
        t = fw_icount_end();
        t0 = min_u32(t0, t);
        fw_icount_begin();
        fw_nop1000();
        t = fw_icount_end();
        t1000 = min_u32(t1000, t);
    }
    overhead_ticks = t_empty;
    ticks_per_1000 = t1000 - t0;
    if (t1000 <= t0 || t1000 == 0xFFFFFFFFu) {
        printf("FW: SysTick does not advance: run QEMU with -icount shift=10\n");
        ticks_per_1000 = 1000; /* then callers get raw ticks */
    }
    calibrating = 0;
    calibrated = 1;
}

uint32_t fw_icount_max(void)
{
    if (!calibrated)
        fw_icount_init();
    return (uint32_t)((uint64_t)(SYST_MASK - overhead_ticks) * 1000u / ticks_per_1000);
}

uint32_t fw_icount_ticks_per_1000(void)
{
    if (!calibrated)
        fw_icount_init();
    return ticks_per_1000;
}

uint32_t fw_icount_overhead_ticks(void)
{
    if (!calibrated)
        fw_icount_init();
    return overhead_ticks;
}

/* ------------------------------------------------------------------ stack painting */
uintptr_t fw__stack_mark;
int fw_stack_overflowed;

/* r0 = top (exclusive, word aligned).  Leaf, touches no stack. */
__attribute__((naked, noinline)) void fw__stack_paint_to(uintptr_t top)
{
    (void)top;
    __asm volatile(
        "movw r1, #:lower16:__stack_bottom\n\t"
        "movt r1, #:upper16:__stack_bottom\n\t"
        "movw r2, #:lower16:0xDEADBEEF\n\t"
        "movt r2, #:upper16:0xDEADBEEF\n\t"
        "1: cmp r1, r0\n\t"
        "bhs 2f\n\t"
        "str r2, [r1], #4\n\t"
        "b 1b\n\t"
        "2: bx lr");
}

/* r0 = top.  Returns the lowest address in [bottom, top) whose word is not the pattern, or top.
 * Leaf, touches no stack. */
__attribute__((naked, noinline)) uintptr_t fw__stack_scan(uintptr_t top)
{
    (void)top;
    __asm volatile(
        "movw r1, #:lower16:__stack_bottom\n\t"
        "movt r1, #:upper16:__stack_bottom\n\t"
        "movw r2, #:lower16:0xDEADBEEF\n\t"
        "movt r2, #:upper16:0xDEADBEEF\n\t"
        "1: cmp r1, r0\n\t"
        "bhs 2f\n\t"
        "ldr r3, [r1]\n\t"
        "cmp r3, r2\n\t"
        "bne 2f\n\t"
        "adds r1, r1, #4\n\t"
        "b 1b\n\t"
        "2: mov r0, r1\n\t"
        "bx lr");
}

/* ------------------------------------------------------------------ checks */
unsigned fw_test_passed, fw_test_failed;

static void tally(int ok)
{
    if (ok)
        fw_test_passed++;
    else
        fw_test_failed++;
}

void fw__check(int ok, const char *file, int line, const char *msg)
{
    tally(ok);
    if (!ok)
        printf("FAIL %s:%d %s\n", file, line, msg);
}

void fw__check_int(int ok, const char *file, int line, const char *msg, long long actual,
                   long long expected)
{
    tally(ok);
    if (!ok)
        printf("FAIL %s:%d %s %lld vs %lld\n", file, line, msg, actual, expected);
}

void fw__check_dbl(int ok, const char *file, int line, const char *msg, double actual,
                   double expected)
{
    tally(ok);
    if (!ok)
        printf("FAIL %s:%d %s %.9g vs %.9g\n", file, line, msg, actual, expected);
}

void fw__check_range(int ok, const char *file, int line, const char *msg, double actual,
                     double lo, double hi)
{
    tally(ok);
    if (!ok)
        printf("FAIL %s:%d %s %.9g vs [%.9g, %.9g]\n", file, line, msg, actual, lo, hi);
}

void fw_result(const char *key, long long value)
{
    printf("RESULT %s %s %lld\n", FW_BOARD, key, value);
}

int fw_test_summary(const char *name)
{
    printf("%s: %u passed, %u failed\n", name, fw_test_passed, fw_test_failed);
    fflush(stdout);
    return fw_test_failed ? 1 : 0;
}
