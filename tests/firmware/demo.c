/* Self-test of the firmware harness: instruction counts of code of known length, a newlib
 * math call, and the stack high-water mark of functions with known frames.
 * Build with -DDEMO_FORCE_FAIL to see a failing check and a non-zero QEMU exit status. */
#include <math.h>
#include <stdint.h>

#include "fw.h"

__attribute__((naked, noinline)) static void nop100(void)
{
    __asm volatile(".rept 100\n\tnop\n\t.endr\n\tbx lr");
}

__attribute__((noinline)) static float call_sinf(float x)
{
    return sinf(x);
}

__attribute__((noinline)) static float call_sqrtf(float x)
{
    return sqrtf(x); /* -O2, hard float: vsqrt.f32 (+ errno path for x < 0) */
}

/* A frame with a known 256-byte local array that is entirely written. */
__attribute__((noinline)) static uint32_t stack_256(uint32_t seed)
{
    volatile uint32_t buf[64];
    for (int i = 0; i < 64; i++)
        buf[i] = seed + (uint32_t)i;
    uint32_t s = 0;
    for (int i = 0; i < 64; i++)
        s += buf[i];
    return s;
}

/* Two such frames, nested. */
__attribute__((noinline)) static uint32_t stack_2x256(uint32_t seed)
{
    volatile uint32_t buf[64];
    for (int i = 0; i < 64; i++)
        buf[i] = seed ^ (uint32_t)i;
    uint32_t s = stack_256(buf[3]);
    for (int i = 0; i < 64; i++)
        s += buf[i];
    return s;
}

__attribute__((naked, noinline)) static uint32_t stack_leaf(uint32_t x)
{
    __asm volatile("adds r0, r0, #1\n\tbx lr"); /* uses no stack at all */
}

volatile float sink; /* keeps results alive */

int main(void)
{
    printf("demo on %s\n", FW_BOARD);

    /* --- calibration */
    uint32_t tp1000 = fw_icount_ticks_per_1000();
    fw_result("systick_ticks_per_1000_insn", tp1000);
    fw_result("icount_overhead_ticks", fw_icount_overhead_ticks());
    fw_result("icount_max_insn", fw_icount_max());
    FW_CHECK(tp1000 > 1000, "SysTick advances under -icount");

    /* --- code of known length */
    uint32_t n;
    fw_icount_begin();
    n = fw_icount_end();
    FW_CHECK_EQ("empty region", n, 0);

    fw_icount_begin();
    __asm volatile(".rept 100\n\tnop\n\t.endr");
    n = fw_icount_end();
    fw_result("inline_100_nops", n);
    FW_CHECK_EQ("100 inline nops", n, 100);

    fw_icount_begin();
    nop100();
    n = fw_icount_end();
    fw_result("call_nop100", n);
    FW_CHECK_EQ("call of 100 nops (bl + 100 + bx)", n, 102);

    fw_icount_begin();
    fw_nop1000();
    n = fw_icount_end();
    fw_result("call_nop1000", n);
    FW_CHECK_EQ("call of 1000 nops (bl + 1000 + bx)", n, 1002);

    fw_icount_begin();
    for (int i = 0; i < 50; i++)
        fw_nop1000();
    n = fw_icount_end();
    fw_result("loop_50_nop1000", n);
    FW_CHECK_RANGE("50 calls of 1000 nops", n, 50 * 1002, 50 * 1002 + 200);

    /* --- newlib math (results go to a volatile sink so no call is dropped) */

    volatile float x = 0.7f;
    float y = 0.f;
    uint32_t counts[3];
    /* the same call site three times: from the second call on the count must repeat exactly (the
       first may differ by one while QEMU translates the code; two different call sites may
       differ by the moves around the call, which depend on the float ABI) */
    for (int i = 0; i < 3; i++) {
        fw_icount_begin();
        y = call_sinf(x);
        counts[i] = fw_icount_end();
        sink = y;
    }
    n = counts[1];
    fw_result("call_newlib_sinf_0.7", n);
    FW_CHECK_NEAR("sinf(0.7)", y, 0.644217687, 1e-6);
    FW_CHECK_RANGE("newlib sinf(0.7) instructions", n, 15, 250);
    FW_CHECK_EQ("instruction count is deterministic", counts[2], counts[1]);

    x = 2.5f; /* needs range reduction */
    fw_icount_begin();
    y = call_sinf(x);
    n = fw_icount_end();
    sink = y;
    fw_result("call_newlib_sinf_2.5", n);
    FW_CHECK_NEAR("sinf(2.5)", y, 0.598472144, 1e-6);
    FW_CHECK_RANGE("newlib sinf(2.5) instructions", n, 15, 300);

    x = 2.0f;
    fw_icount_begin();
    y = call_sqrtf(x);
    n = fw_icount_end();
    sink = y;
    fw_result("call_sqrtf", n);
    FW_CHECK_NEAR("sqrtf(2)", y, 1.41421356, 1e-6);
    FW_CHECK_RANGE("sqrtf is a few FPU instructions", n, 2, 20);

    /* --- stack */
    fw_result("stack_size", (long long)((uintptr_t)__stack_top - (uintptr_t)__stack_bottom));
    fw_result("stack_free_in_main", fw_stack_free());
    uint32_t d;
    d = FW_STACK_DEPTH(stack_leaf(1));
    fw_result("stack_leaf", d);
    FW_CHECK_EQ("leaf function uses no stack", d, 0);

    d = FW_STACK_DEPTH(stack_256(7));
    fw_result("stack_256_array", d);
    FW_CHECK_RANGE("256-byte local array", d, 256, 256 + 32);

    d = FW_STACK_DEPTH(stack_2x256(7));
    fw_result("stack_2x256_array", d);
    FW_CHECK_RANGE("two nested 256-byte arrays", d, 512, 512 + 64);
    FW_CHECK(!fw_stack_overflowed, "no stack overflow");

#ifdef DEMO_FORCE_FAIL
    FW_CHECK_EQ("forced failure", 41, 42);
#endif
    return fw_test_summary("demo");
}
