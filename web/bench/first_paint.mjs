// Page size and first paint of the charting libraries the report page could embed: for each,
// one self-contained HTML file with the library inlined and 10 line charts of 9 series x 51
// points (a problem's views), opened in headless Chromium from disk; prints the file size and
// the time from navigation to the last chart drawn (median of 5 loads).
//
// usage: node web/bench/first_paint.mjs [SCRATCH]
//   Installs the candidates into SCRATCH (default /tmp/trajbench-chart-bench) with npm: this
//   one needs the npm registry, the page's build does not.
import {execFileSync} from "node:child_process";
import {createRequire} from "node:module";
import {mkdirSync, readFileSync, writeFileSync, statSync} from "node:fs";
import {dirname, join} from "node:path";
import {fileURLToPath, pathToFileURL} from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const {chromium} = createRequire(join(here, "../package.json"))("playwright-core");
const scratch = process.argv[2] || "/tmp/trajbench-chart-bench";
mkdirSync(scratch, {recursive: true});
const packages = ["@observablehq/plot@0.6.17", "d3@7.9.0", "uplot@1.6.32", "echarts@6.1.0",
                  "vega@6.4.0", "vega-lite@6.5.0", "vega-embed@7.5.0", "plotly.js-dist-min@4.3.1"];
execFileSync("npm", ["install", "--no-audit", "--no-fund", "--prefix", scratch, ...packages],
             {stdio: "inherit"});
const file = (path) => readFileSync(join(scratch, "node_modules", path), "utf8");

// The data: 9 series of 51 points, x log-spaced.
const series = Array.from({length: 9}, (_, s) => Array.from({length: 51}, (_, i) => ({
  x: 10 ** (i / 10), y: 1 - Math.exp(-(i + 1) / (10 + 3 * s)), s: `A${s}`})));
const data = JSON.stringify(series);
const charts = 10;
const candidates = {
  "Observable Plot + d3": {
    scripts: [file("d3/dist/d3.min.js"), file("@observablehq/plot/dist/plot.umd.min.js")],
    draw: `for (let c = 0; c < ${charts}; ++c) document.body.append(Plot.plot({width: 720,
      height: 380, x: {type: "log"}, marks: [Plot.line(DATA.flat(), {x: "x", y: "y", stroke: "s"})]}));`,
  },
  "uPlot": {
    scripts: [file("uplot/dist/uPlot.iife.min.js")],
    draw: `for (let c = 0; c < ${charts}; ++c) new uPlot({width: 720, height: 380,
      scales: {x: {time: false, distr: 3}}, series: [{}, ...DATA.map((s) => ({label: s[0].s,
      stroke: "#333"}))]}, [DATA[0].map((p) => p.x), ...DATA.map((s) => s.map((p) => p.y))],
      document.body);`,
  },
  "ECharts (SVG renderer)": {
    scripts: [file("echarts/dist/echarts.min.js")],
    draw: `for (let c = 0; c < ${charts}; ++c) { const div = document.createElement("div");
      div.style.width = "720px"; div.style.height = "380px"; document.body.append(div);
      echarts.init(div, null, {renderer: "svg"}).setOption({animation: false,
        xAxis: {type: "log"}, yAxis: {type: "value"},
        series: DATA.map((s) => ({type: "line", showSymbol: false,
                                  data: s.map((p) => [p.x, p.y])}))}); }`,
  },
  "Vega-Lite + Vega + vega-embed": {
    scripts: [file("vega/build/vega.min.js"), file("vega-lite/build/vega-lite.min.js"),
              file("vega-embed/build/vega-embed.min.js")],
    draw: `Promise.all(Array.from({length: ${charts}}, () => { const div = document.createElement("div");
      document.body.append(div); return vegaEmbed(div, {width: 720, height: 380,
        data: {values: DATA.flat()}, mark: "line", encoding: {x: {field: "x", type: "quantitative",
        scale: {type: "log"}}, y: {field: "y", type: "quantitative"}, color: {field: "s"}}},
        {renderer: "svg", actions: false}); })).then(() => { window.done = performance.now(); });`,
    async: true,
  },
  "Plotly": {
    scripts: [file("plotly.js-dist-min/plotly.min.js")],
    draw: `for (let c = 0; c < ${charts}; ++c) { const div = document.createElement("div");
      document.body.append(div); Plotly.newPlot(div, DATA.map((s) => ({x: s.map((p) => p.x),
      y: s.map((p) => p.y), mode: "lines"})), {width: 720, height: 380, xaxis: {type: "log"}}); }`,
  },
};

const browser = await chromium.launch({executablePath: "/usr/bin/chromium",
                                       args: ["--no-sandbox", "--disable-gpu"]});
console.log("library | page size (KB) | first paint, median of 5 (ms)");
for (const [name, candidate] of Object.entries(candidates)) {
  const html = `<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>` +
    candidate.scripts.map((s) => `<script>${s}</script>`).join("") +
    `<script>const DATA = ${data};</script><script>${candidate.draw}` +
    (candidate.async ? "" : "window.done = performance.now();") + `</script></body></html>`;
  const path = join(scratch, `${name.replace(/[^A-Za-z]+/g, "_")}.html`);
  writeFileSync(path, html);
  const times = [];
  for (let run = 0; run < 5; ++run) {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(path).href);
    await page.waitForFunction(() => window.done !== undefined, null, {timeout: 60000});
    times.push(await page.evaluate(() => window.done));
    await page.close();
  }
  times.sort((a, b) => a - b);
  console.log(`${name} | ${(statSync(path).size / 1024).toFixed(0)} | ${times[2].toFixed(0)}`);
}
await browser.close();
