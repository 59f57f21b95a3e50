// Opens a report.html in headless Chromium with the network cut off and checks what the page
// shows against the report.json beside it: no console error, every view drawn with one series
// per algorithm, the ECDF over all targets equal to report.json's, a target-range change and
// an algorithm toggle changing what is drawn, the tables' numbers equal to report.json's, and
// the charts saved as SVG and PNG.
//
// usage: node report_page_test.mjs DIR [--expect-notes VIEW,...] [--expect-partial]
//                                    [--screenshots OUT]
//   DIR holds report.html, report.json (and suite.json for a suite's run). --expect-notes names
//   the views that must say why they cannot show the folder (and draw nothing); with
//   --expect-partial the page must say the folder is partial.
import {createRequire} from "node:module";
import {readFileSync, mkdirSync} from "node:fs";
import {dirname, join, resolve} from "node:path";
import {fileURLToPath, pathToFileURL} from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(here, "../../web/package.json"));
const {chromium} = require("playwright-core");

const args = process.argv.slice(2);
const dir = resolve(args[0]);
const option = (name) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : null;
};
const expectNotes = new Set((option("--expect-notes") || "").split(",").filter(Boolean));
const screenshots = option("--screenshots");
const expectPartial = args.includes("--expect-partial");
const report = JSON.parse(readFileSync(join(dir, "report.json"), "utf8"));
let suite = null;
try {
  suite = JSON.parse(readFileSync(join(dir, "suite.json"), "utf8"));
} catch {}

let failures = 0;
const check = (ok, what) => {
  if (!ok) {
    failures += 1;
    console.log(`FAIL: ${what}`);
  }
};

const browser = await chromium.launch({
  executablePath: process.env.TRAJBENCH_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu"],
});
const context = await browser.newContext({offline: true, acceptDownloads: true,
                                          viewport: {width: 1200, height: 900}});
const page = await context.newPage();
const requests = [];
await page.route("**/*", (route) => {
  const url = route.request().url();
  if (url.startsWith("file:") || url.startsWith("data:") || url.startsWith("blob:")) {
    return route.continue();
  }
  requests.push(url);
  return route.abort();
});
const errors = [];
page.on("console", (message) => {
  if (message.type() === "error") errors.push(message.text());
});
page.on("pageerror", (error) => errors.push(String(error)));

const start = Date.now();
await page.goto(pathToFileURL(join(dir, "report.html")).href);
await page.waitForSelector("body[data-ready=true]", {timeout: 30000});
console.log(`page ready in ${Date.now() - start} ms`);

const warning = await page.$eval("body", (b) => b.querySelector(".warning")?.textContent || "");
check(expectPartial ? warning.includes(report.partial) && report.partial !== ""
                    : warning === "", `the partial-folder warning: "${warning}"`);

const algorithms = [];
for (const p of report.problems) for (const c of p.cells) {
  if (!algorithms.includes(c.algorithm)) algorithms.push(c.algorithm);
}

// The view's drawn series (what the page says) and its line paths (what is in the SVG).
const viewState = (name) => page.$eval(`.figure[data-view="${name}"]`, (body) => ({
  series: Number(body.dataset.series),
  lines: [...body.querySelectorAll('g[aria-label="line"] path')].map((p) => p.getAttribute("d")),
  dots: body.querySelectorAll('g[aria-label="dot"] circle').length,
  rows: body.querySelectorAll("tbody tr").length,
  svgs: body.querySelectorAll(":scope > svg").length,
  note: body.parentElement.querySelector(".note").hidden
    ? "" : body.parentElement.querySelector(".note").textContent,
}));

const names = [suite ? "ranking" : "table", "cd", "aggregated", "cells", "ecdf", "ert",
               "fixed-budget", "convergence", "finals", "workspace"];
const problem = report.problems[0];
const anytimeProblem = report.anytime && report.anytime.problems.find((p) => p.label === problem.label);
const lineViews = {aggregated: report.anytime ? report.anytime.aggregated.length : 0,
                   ecdf: anytimeProblem ? anytimeProblem.cells.length : 0,
                   ert: anytimeProblem ? anytimeProblem.cells.length : 0,
                   "fixed-budget": anytimeProblem ? anytimeProblem.cells.length : 0,
                   convergence: report.convergence.filter((c) => c.problem === problem.label).length};

for (const name of names) {
  const state = await viewState(name);
  if (expectNotes.has(name)) {
    check(state.note !== "", `${name}: no note saying why it shows nothing`);
    check(state.series === 0, `${name}: ${state.series} series drawn where none can be`);
    continue;
  }
  check(!state.note.startsWith("This view could not be drawn"), `${name}: ${state.note}`);
  if (name in lineViews) {
    check(state.series === lineViews[name], `${name}: ${state.series} series, expected ${lineViews[name]}`);
    check(state.lines.length === lineViews[name],
          `${name}: ${state.lines.length} lines in the SVG, expected ${lineViews[name]}`);
  }
}
check((await viewState("cells")).rows === problem.cells.length, "cells: one row per algorithm");
const finalsDrawn = problem.cells.reduce((n, c) => n + c.final_values.filter((v) => v !== null).length, 0);
check((await viewState("finals")).dots === finalsDrawn,
      `finals: ${(await viewState("finals")).dots} dots, expected ${finalsDrawn}`);
if (suite) {
  check((await viewState("ranking")).rows === suite.overall.algorithms.length, "ranking: rows");
}

// The numbers in the page equal report.json's (7 significant digits, as report.md).
const close = (text, value) => Math.abs(Number(text) - value) <= 5e-7 * Math.abs(value) + 1e-300;
const cellsTable = await page.$$eval('.figure[data-view="cells"] tbody tr',
                                     (rows) => rows.map((r) => [...r.children].map((td) => td.textContent)));
for (const row of cellsTable) {
  const cell = problem.cells.find((c) => c.algorithm === row[0]);
  check(cell !== undefined, `cells: unknown algorithm ${row[0]}`);
  if (!cell) continue;
  for (const [column, key] of [[2, "mean"], [4, "median"], [5, "q1"], [6, "q3"], [7, "min"]]) {
    check(close(row[column], cell[key]), `cells: ${row[0]} ${key} ${row[column]} vs ${cell[key]}`);
  }
  check(row[1] === String(cell.n), `cells: ${row[0]} n`);
}
if (suite) {
  const ranking = await page.$$eval('.figure[data-view="ranking"] tbody tr',
                                    (rows) => rows.map((r) => [...r.children].map((td) => td.textContent)));
  for (const row of ranking) {
    const entry = suite.overall.algorithms.find((a) => row[0].startsWith(a.algorithm));
    check(entry && Math.abs(Number(row[1]) - entry.mean_rank) <= 0.005, `ranking: ${row[0]} mean rank`);
    check(entry && Math.abs(Number(row[2]) - entry.mean_auc) <= 0.0005, `ranking: ${row[0]} AUC`);
  }
  const sorted = ranking.map((r) => Number(r[1]));
  check(sorted.every((v, i) => i === 0 || sorted[i - 1] <= v), "ranking: sorted by mean rank");
  await page.click('.figure[data-view="ranking"] th:nth-child(3)');
  const byAuc = await page.$$eval('.figure[data-view="ranking"] tbody tr td:nth-child(3)',
                                  (cells) => cells.map((c) => Number(c.textContent)));
  check(byAuc.every((v, i) => i === 0 || byAuc[i - 1] >= v), "ranking: a click sorts by AUC");
}

if (anytimeProblem) {
  // The ECDF over all targets, computed in the page from the runtimes, is report.json's.
  const computed = await page.evaluate((label) => {
    const p = JSON.parse(document.getElementById("trajbench-data").textContent)
      .report.anytime.problems.find((q) => q.label === label);
    return p.cells.map((c) => window.trajbenchPage.ecdfOver(c, 0, p.targets.length - 1,
                                                            c.ecdf.map((e) => e[0])));
  }, problem.label);
  anytimeProblem.cells.forEach((cell, i) => {
    cell.ecdf.forEach(([budget, fraction], j) => {
      check(Math.abs(computed[i][j].fraction - fraction) < 1e-12,
            `ecdf ${cell.algorithm} at ${budget}: ${computed[i][j].fraction} vs ${fraction}`);
    });
  });

  // A narrower target range changes the curves.
  const before = (await viewState("ecdf")).lines;
  await page.$eval("#target-from", (input) => {
    input.value = String(Math.floor(Number(input.max) / 2));
    input.dispatchEvent(new Event("input"));
  });
  const after = (await viewState("ecdf")).lines;
  check(after.length === before.length, "ecdf: a target change keeps the series");
  check(after.some((d, i) => d !== before[i]), "ecdf: a target-range change draws nothing new");
}

// An algorithm toggled off leaves every chart.
const hidden = algorithms[0];
await page.click(`input[data-algorithm="${hidden}"]`);
for (const name of ["aggregated", "ecdf", "ert", "fixed-budget", "convergence"]) {
  if (expectNotes.has(name) || !(name in lineViews)) continue;
  const state = await viewState(name);
  check(state.lines.length === lineViews[name] - 1,
        `${name}: ${state.lines.length} lines after hiding ${hidden}, expected ${lineViews[name] - 1}`);
}
check((await viewState("cells")).rows === problem.cells.length - 1, "cells: the hidden row stays");
await page.click(`input[data-algorithm="${hidden}"]`);

// Saving: the SVG is one svg document, the PNG a PNG.
const viewToSave = expectNotes.has("convergence") ? "finals" : "convergence";
for (const [button, magic] of [["Save SVG", "<svg"], ["Save PNG", "\x89PNG"]]) {
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.click(`#view-${viewToSave} button:text("${button}")`),
  ]);
  const path = await download.path();
  const head = readFileSync(path).subarray(0, 4).toString("latin1");
  check(head === magic, `${button}: the file starts with ${JSON.stringify(head)}`);
}

// Each problem draws, the 3D ones as three projections.
for (const p of report.problems) {
  await page.selectOption("#problem-select", p.label);
  const state = await viewState("workspace");
  if (expectNotes.has("workspace")) continue;
  const dimension = JSON.parse(await page.$eval("#trajbench-data", (s) => s.textContent))
    .workspaces[p.label].dimension;
  if (dimension) {
    check(state.svgs === (dimension === 3 ? 3 : 1), `workspace ${p.label}: ${state.svgs} charts`);
  }
  for (const name of names.slice(3)) {
    const s = await viewState(name);
    check(!s.note.startsWith("This view could not be drawn"), `${p.label} ${name}: ${s.note}`);
  }
}

if (screenshots) {
  mkdirSync(screenshots, {recursive: true});
  await page.selectOption("#problem-select", report.problems[0].label);
  for (const name of ["ecdf", "workspace"]) {
    await page.locator(`#view-${name}`).screenshot({path: join(screenshots, `report-page-${name}.png`)});
  }
}

check(errors.length === 0, `console errors: ${errors.join(" | ")}`);
check(requests.length === 0, `network requests: ${requests.join(" ")}`);
await browser.close();
console.log(failures ? `${failures} checks failed` : `report page: all checks passed (${dir})`);
process.exit(failures ? 1 : 0);
