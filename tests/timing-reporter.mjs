// A Playwright reporter beside `list`: where the time went, per spec file, at
// the end of the run, and the counts for scripts/test.sh's summary table
// (written as JSON to WMS_STAGE_REPORT when set). A file's time is the sum of
// its tests' durations (retries included); with several workers the run's
// wall time is less than the sum.
import { writeFileSync } from "node:fs";
import { relative } from "node:path";

/** @implements {import("@playwright/test/reporter").Reporter} */
export default class TimingReporter {
  constructor() {
    /** @type {Map<string, { seconds: number, tests: number }>} */
    this.files = new Map();
    this.counts = { passed: 0, failed: 0, skipped: 0, flaky: 0 };
    /** @type {string[]} */
    this.skips = [];
  }

  printsToStdio() {
    return false; // `list` prints the tests; this adds its table at the end only
  }

  /** @param {import("@playwright/test/reporter").TestCase} test @param {import("@playwright/test/reporter").TestResult} result */
  onTestEnd(test, result) {
    const file = relative(process.cwd(), test.location.file);
    const f = this.files.get(file) ?? { seconds: 0, tests: 0 };
    f.seconds += result.duration / 1000;
    if (result.retry === 0) f.tests++;
    this.files.set(file, f);
  }

  /** @param {import("@playwright/test/reporter").FullResult} full */
  onEnd(full) {
    // Counted once per test, from its final outcome (onTestEnd runs once per attempt).
    for (const test of this.suite?.allTests() ?? []) {
      const outcome = test.outcome();
      if (outcome === "expected") this.counts.passed++;
      else if (outcome === "flaky") this.counts.flaky++;
      else if (outcome === "skipped") {
        this.counts.skipped++;
        const why = test.annotations.find((a) => a.type === "skip")?.description;
        if (why) this.skips.push(why);
      } else this.counts.failed++;
    }
    const rows = [...this.files].sort((a, b) => b[1].seconds - a[1].seconds);
    const width = Math.max(10, ...rows.map(([f]) => f.length));
    const lines = rows.map(([f, { seconds, tests }]) => `  ${f.padEnd(width)}  ${String(tests).padStart(4)}  ${seconds.toFixed(1).padStart(7)} s`);
    console.log(`\ntime per spec file (sum of its tests' durations; ${full.status}, ${(full.duration / 1000).toFixed(1)} s wall):\n  ${"file".padEnd(width)}  tests     time\n${lines.join("\n")}`);
    const out = process.env.WMS_STAGE_REPORT;
    if (out) {
      const files = rows.map(([f, { seconds, tests }]) => [f, tests, Number(seconds.toFixed(1))]);
      writeFileSync(out, JSON.stringify({ ...this.counts, failed: this.counts.failed, skips: [...new Set(this.skips)], files }));
    }
  }

  /** @param {import("@playwright/test/reporter").FullConfig} _config @param {import("@playwright/test/reporter").Suite} suite */
  onBegin(_config, suite) {
    this.suite = suite;
  }
}
