// The monitor's page in a real browser (Debian's chromium, headless, driven by playwright-core),
// as a person would use it: the active state's box changes as the run goes on, a click shows a
// state's values, a breakpoint set on the page pauses the run and a click resumes it, the end of
// the run shows in the header; then the replay of the run's trace
// steps and seeks. Screenshots (PNG) are kept in OUT_DIR as artifacts.
//
// usage: node monitor-page.mjs SCC GROUPFILE OUT_DIR
import { spawn } from "node:child_process";
import { once } from "node:events";
import path from "node:path";
import { chromium } from "playwright-core";

const [scc, group, out] = process.argv.slice(2);
let failures = 0;
const check = (ok, what) => {
  console.log((ok ? "ok:   " : "FAIL: ") + what);
  if (!ok) failures++;
};

// Starts a process and resolves with it and the URL it prints on stderr.
function startWithUrl(args) {
  const child = spawn(scc, args, { stdio: ["ignore", "pipe", "pipe"] });
  let err = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("no URL in 20 s: " + err)), 20000);
    child.stderr.on("data", (d) => {
      err += d;
      const m = err.match(/(http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) {
        clearTimeout(timer);
        resolve({ child, url: m[1] });
      }
    });
    child.on("exit", (code) => reject(new Error(`exited with ${code}: ${err}`)));
  });
}

const activeBox = (page, p) => page.locator(`rect[data-path="${p}"].active`);
const trace = path.join(out, "monitor-browser-trace.jsonl");
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--headless=new"],
});
let run, replay;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  ({ child: run } = await startWithUrl(["run", "--single-process", group, "Steps", "--monitor",
                                         "127.0.0.1:0", "--monitor-wait", "--trace", trace])
    .then((r) => { page.goto(r.url); return r; }));
  const runExit = once(run, "exit");
  await activeBox(page, "Steps/First").waitFor({ timeout: 10000 });
  check(true, "the first state's box is outlined as active");
  await page.locator('rect[data-path="Steps/First"]').click();
  await page.locator("#values td", { hasText: '"one"' }).waitFor({ timeout: 5000 });
  check(true, "a click on First shows its input label = \"one\"");
  await page.screenshot({ path: path.join(out, "monitor-first.png") });
  await activeBox(page, "Steps/Second").waitFor({ timeout: 5000 });
  check(await activeBox(page, "Steps/First").count() === 0,
        "when Second is active, First is no longer outlined");
  await page.screenshot({ path: path.join(out, "monitor-second.png") });
  // A breakpoint from the page: before Third is entered the run pauses, and a click goes on.
  await page.locator('rect[data-path="Steps/Third"]').click({ position: { x: 4, y: 4 } });
  await page.locator("#breakHere").check();
  await page.locator("#pausebar.on", { hasText: "paused before Steps/Third" }).waitFor({ timeout: 5000 });
  check(true, "a breakpoint set on the page pauses the run before Third");
  await page.locator('rect[data-path="Steps/Third"].paused').waitFor({ timeout: 2000 });
  await page.screenshot({ path: path.join(out, "monitor-paused.png") });
  await new Promise((r) => setTimeout(r, 1500));
  check(await activeBox(page, "Steps/Third").count() === 0 &&
        await page.locator("#pausebar.on").count() === 1, "1.5 s later it is still paused");
  await page.locator("#resume").click();
  await activeBox(page, "Steps/Third").waitFor({ timeout: 5000 });
  check(await page.locator("#pausebar.on").count() === 0, "continue: Third is entered, the bar goes");
  await page.locator("header.finished").waitFor({ timeout: 10000 });
  const status = await page.locator("#status").textContent();
  check(/ended: Done \(Success\)/.test(status), "the header shows how the run ended: " + status);
  const log = await page.locator("#log").textContent();
  check(/transition Steps: Second -> Third \(Next\)/.test(log), "the event log has the transitions");
  await page.screenshot({ path: path.join(out, "monitor-ended.png") });
  const [code] = await runExit;
  check(code === 0, "scc run exits 0");

  // The replay of the same run.
  let url;
  ({ child: replay, url } = await startWithUrl(["monitor", trace, group, "--listen", "127.0.0.1:0"]));
  await page.goto(url);
  await page.locator("#status", { hasText: "replay of" }).waitFor({ timeout: 5000 });
  check(await page.locator("rect.active").count() === 0, "the replay starts before the run");
  for (let k = 0; k < 3; k++) await page.locator("#step").click();
  check(await activeBox(page, "Steps/First").count() === 1, "three steps in, First is active");
  const max = Number(await page.locator("#position").getAttribute("max"));
  await page.locator("#position").fill(String(Math.floor(max * 0.6)));
  const midActive = await page.locator("rect.active").evaluateAll((rs) => rs.map((r) => r.dataset.path));
  check(midActive.includes("Steps") && !midActive.includes("Steps/First"),
        "seeking to 60% shows a later state: " + midActive.join(", "));
  await page.screenshot({ path: path.join(out, "monitor-replay.png") });
} catch (e) {
  check(false, String(e));
} finally {
  await browser.close();
  for (const c of [run, replay]) if (c && c.exitCode === null) c.kill("SIGINT");
}
console.log(`${failures} failed`);
process.exit(failures ? 1 : 0);
