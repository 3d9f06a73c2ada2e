// The monitor's page in a real browser (Debian's chromium, headless, driven by playwright-core),
// as a person would use it: the active state's box changes as the run goes on, a click shows a
// state's values, a breakpoint set on the page pauses the run and a click resumes it, the end of
// the run shows in the header; then the replay of the run's trace
// steps and seeks; then a remote state's substates are outlined as its offerer runs them; then,
// on a simulated robot, the conditions panel draws the installed
// condition's term with a red literal that turns green. Screenshots (PNG) are kept in OUT_DIR as
// artifacts.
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

// Conditions, on the YouBot's table: Watch waits for the cube to be pushed sideways (at 3 s of
// simulated time). Its literal on cube.y is red (false) first, then green (true) as it fires.
async function conditionsPanel(page, scene) {
  const conditionsGroup = path.join(data, "MonitorTests/source/MonitorTests/statecharts",
                                    "ConditionsGroup/ConditionsGroup.scgxml");
  let url;
  ({ child: pushed, url } = await startWithUrl(["run", "--scene", scene, "--sim-speed", "1",
                                                conditionsGroup, "Pushed", "--monitor",
                                                "127.0.0.1:0", "--monitor-wait"]));
  const pushedExit = once(pushed, "exit");
  await page.goto(url);
  const literal = (where, value) =>
    page.locator(`${where} .node.${value}[data-op="literal"]`, { hasText: "ObjectMemoryObserver.cube.y smaller" });
  const red = literal("#conditionList .cond:not(.removed)", "false");
  await red.waitFor({ timeout: 15000 });
  const colour = (l) => l.evaluate((e) => getComputedStyle(e).backgroundColor.match(/\d+/g).map(Number));
  const [r1, g1] = await colour(red);
  check(r1 > g1 && (await red.textContent()).startsWith("\u2717 ") &&
        /smaller\(\$sideways = -15(\.0)?\)/.test(await red.textContent()),
        "Watch's literal on cube.y is red, marked \u2717, with $sideways as installed: " + await red.textContent());
  const watchHead = await page.locator("#conditionList h3").first().textContent();
  check(watchHead === "Pushed/Watch", "the condition is listed under the state that installed it: " + watchHead);
  check(await page.locator('#conditionList .cond:not(.removed) .node.false[data-op="and"]').count() === 1 &&
        await page.locator('#conditionList .cond:not(.removed) .node.true[data-op="not"]').count() === 1,
        "the And over it is red, the Not beside it green");
  await page.screenshot({ path: path.join(out, "monitor-conditions.png") });
  const green = literal("#conditionList .cond.removed", "true");
  await green.waitFor({ timeout: 15000 });
  const [r2, g2] = await colour(green);
  const head = await page.locator("#conditionList .cond.removed .head").textContent();
  check(g2 > r2 && (await green.textContent()).startsWith("\u2713 ") && /^true, fired [\d.]+ s after its install/.test(head),
        "when the cube is pushed the literal turns green (\u2713) and the condition fired: " + head);
  check(await page.locator("#conditionList .cond:not(.removed)").count() === 0,
        "with Watch left, no condition is installed");
  await page.screenshot({ path: path.join(out, "monitor-conditions-fired.png") });
  await page.locator("header.finished").waitFor({ timeout: 10000 });
  const [pushedCode] = await pushedExit;
  check(pushedCode === 0, "scc run of Pushed exits 0");
}

// A remote state followed into its offerer: Visit's Away is MonitorGroup::Steps, run by
// MonitorGroup's scc-offerer; its substates are drawn inside it and outlined as they run there.
async function remoteVisit(page) {
  const callerGroup = path.join(data, "MonitorTests/source/MonitorTests/statecharts",
                                "MonitorCallerGroup/MonitorCallerGroup.scgxml");
  let url;
  ({ child: visiting, url } = await startWithUrl(["run", "-P", data, callerGroup, "Visit",
                                                  "--monitor", "127.0.0.1:0", "--monitor-wait"]));
  const visitExit = once(visiting, "exit");
  await page.goto(url);
  await activeBox(page, "Visit/Away/First").waitFor({ timeout: 10000 });
  await activeBox(page, "Visit/Away/Second").waitFor({ timeout: 5000 });
  check(await activeBox(page, "Visit/Away/First").count() === 0 &&
        await activeBox(page, "Visit/Away").count() === 1,
        "inside the remote state Away, Second is outlined as the offerer runs it, First no longer");
  await page.screenshot({ path: path.join(out, "monitor-remote.png") });
  await page.locator("header.finished").waitFor({ timeout: 10000 });
  const [code] = await visitExit;
  check(code === 0, "scc run of Visit exits 0");
}

const data = path.resolve(path.dirname(group), "../../../../..");  // tests/monitor/data
const activeBox = (page, p) => page.locator(`rect[data-path="${p}"].active`);
const trace = path.join(out, "monitor-browser-trace.jsonl");
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--headless=new"],
});
let run, replay, pushed, visiting;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  ({ child: run } = await startWithUrl(["run", "--single-process", group, "Steps", "--monitor",
                                         "127.0.0.1:0", "--monitor-wait", "--trace", trace])
    .then((r) => { page.goto(r.url); return r; }));
  const runExit = once(run, "exit");
  await activeBox(page, "Steps/First").waitFor({ timeout: 10000 });
  check(true, "the first state's box is outlined as active");
  check(/need a simulated robot/.test(await page.locator("#conditionList").textContent()),
        "without a robot the conditions panel says there are none and why");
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
  // At 60% of the records, or a few records on (a record between a state's exit and the next
  // one's entry has no leaf active), Second or Third is active, and nothing else below Steps.
  const activeNow = () => page.locator("rect.active").evaluateAll((rs) => rs.map((r) => r.dataset.path));
  let midActive = [];
  for (let at = Math.floor(max * 0.6); at < Math.floor(max * 0.6) + 6; at++) {
    await page.locator("#position").fill(String(at));
    midActive = await activeNow();
    if (midActive.some((p) => p.startsWith("Steps/"))) break;
  }
  const later = midActive.filter((p) => p === "Steps/Second" || p === "Steps/Third");
  check(midActive.includes("Steps") && !midActive.includes("Steps/First") && later.length === 1 &&
        midActive.filter((p) => p.startsWith("Steps/")).length === 1,
        "seeking to 60% shows one later state active, Second or Third: " + midActive.join(", "));
  await page.locator("#position").fill("3");
  const back = await activeNow();
  check(back.includes("Steps/First") && !back.includes(later[0]),
        "seeking back to where three steps led shows First again, not " + later[0] + ": " + back.join(", "));
  await page.locator("#position").fill(String(Math.floor(max * 0.6)));
  await page.screenshot({ path: path.join(out, "monitor-replay.png") });
  check(!(await page.locator("#conditions").isVisible()), "the replay shows no conditions panel");
  replay.kill("SIGINT");

  await remoteVisit(page);

  // ctest says which scene, or "none" in a build without the simulation.
  const scene = process.env.SCC_MONITOR_SCENE || path.join(data, "cube-push.scene.json");
  if (scene === "none") console.log("skip: the conditions panel (built without the simulation)");
  else await conditionsPanel(page, scene);
} catch (e) {
  check(false, String(e));
} finally {
  await browser.close();
  for (const c of [run, replay, pushed, visiting]) if (c && c.exitCode === null) c.kill("SIGINT");
}
console.log(`${failures} failed`);
process.exit(failures ? 1 : 0);
