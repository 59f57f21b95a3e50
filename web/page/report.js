// The report page: every table and chart of report.html, drawn from the data that
// `trajbench report` embeds (report.json's content, suite.json's for a suite's run, and the
// workspace rasters). Plain JavaScript over d3 and Observable Plot, which the page embeds too.
"use strict";

(function () {
  const data = JSON.parse(document.getElementById("trajbench-data").textContent);
  const report = data.report;
  const suite = data.suite;
  const workspaces = data.workspaces || {};
  const yours = new Set(data.yours || []);
  const anytime = report.anytime;

  // Paul Tol's "muted" scheme: nine colours that stay apart for the common forms of colour
  // blindness; a tenth algorithm on reuses them with dashes.
  const PALETTE = ["#332288", "#88CCEE", "#44AA99", "#117733", "#999933", "#DDCC77", "#CC6677",
                   "#882255", "#AA4499"];
  const algorithms = [];
  for (const problem of report.problems) {
    for (const cell of problem.cells) {
      if (!algorithms.includes(cell.algorithm)) algorithms.push(cell.algorithm);
    }
  }
  const colourOf = new Map(algorithms.map((a, i) => [a, PALETTE[i % PALETTE.length]]));
  const dashOf = (a) => (algorithms.indexOf(a) >= PALETTE.length ? "6,3" : null);
  const colourScale = {domain: algorithms, range: algorithms.map((a) => colourOf.get(a))};

  const state = {
    shown: new Set(algorithms),
    problem: report.problems.length ? report.problems[0].label : null,
    targets: null,  // [first, last] indices into the problem's targets, inclusive
  };

  // --- numbers, as report.md writes them -------------------------------------------------

  // C's %.{digits}g: significant digits, trailing zeros dropped, exponent form outside
  // [1e-4, 10^digits).
  function general(value, digits) {
    if (value === null || value === undefined || Number.isNaN(value)) return "-";
    if (!Number.isFinite(value)) return value > 0 ? "inf" : "-inf";
    if (value === 0) return "0";
    const [mantissa, exponentText] = value.toExponential(digits - 1).split("e");
    const exponent = Number(exponentText);
    const strip = (text) => (text.includes(".") ? text.replace(/\.?0+$/, "") : text);
    if (exponent < -4 || exponent >= digits) {
      const sign = exponent < 0 ? "-" : "+";
      return `${strip(mantissa)}e${sign}${String(Math.abs(exponent)).padStart(2, "0")}`;
    }
    return strip(value.toFixed(Math.max(0, digits - 1 - exponent)));
  }
  // report.md's Number: 7 significant digits; a value JSON could not hold (infinite) is null.
  const number = (value) => (value === null ? "inf" : general(value, 7));
  const fixed = (value, decimals) => (value === null ? "-" : value.toFixed(decimals));
  const percent = (rate) => `${(100 * rate).toFixed(0)}%`;
  // C's %.2e, as suite.md writes gaps.
  function exponential(value, decimals) {
    if (value === null || value === undefined) return "-";
    const [mantissa, exponent] = value.toExponential(decimals).split("e");
    const e = Number(exponent);
    return `${mantissa}e${e < 0 ? "-" : "+"}${String(Math.abs(e)).padStart(2, "0")}`;
  }

  // --- page structure ----------------------------------------------------------------------

  function element(tag, attributes = {}, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attributes)) {
      if (key === "class") node.className = value;
      else if (key === "text") node.textContent = value;
      else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
      else node.setAttribute(key, value);
    }
    for (const child of children) if (child !== null) node.append(child);
    return node;
  }

  const views = new Map();  // name -> {section, body, note, render}

  // A view: its title, the one line that says what its metric means, a body for the chart or
  // the table, and buttons that save the chart.
  function addView(parent, name, title, meaning, render, savable = true) {
    const body = element("div", {class: "figure", "data-view": name});
    const note = element("p", {class: "note", hidden: ""});
    const tools = element("div", {class: "tools"});
    if (savable) {
      tools.append(element("button", {type: "button", text: "Save SVG",
                                      onclick: () => saveSvg(body, name)}),
                   element("button", {type: "button", text: "Save PNG",
                                      onclick: () => savePng(body, name)}));
    }
    const section = element("section", {class: "view", id: `view-${name}`},
                            element("h3", {text: title}),
                            element("p", {class: "meaning", text: meaning}), note, body, tools);
    parent.append(section);
    views.set(name, {section, body, note, render, tools});
  }

  // Says in the view why it shows nothing (or what it leaves out), instead of failing.
  function say(view, text) {
    view.note.hidden = !text;
    view.note.textContent = text || "";
  }

  function show(view, nodes, series) {
    view.body.replaceChildren(...nodes);
    view.body.dataset.series = String(series);
    view.tools.hidden = nodes.length === 0;
  }

  function renderView(name) {
    const view = views.get(name);
    say(view, "");
    try {
      view.render(view);
    } catch (error) {
      show(view, [], 0);
      say(view, `This view could not be drawn: ${error.message}`);
      console.warn(error);
    }
  }

  function renderAll() {
    for (const name of views.keys()) renderView(name);
  }

  // --- saving a chart ------------------------------------------------------------------------

  // The view's charts (one, or a 3D task's three projections) side by side in one SVG.
  function combinedSvg(body) {
    const charts = [...body.querySelectorAll("svg")].filter((svg) => svg.parentElement.closest("svg") === null);
    if (charts.length === 0) return null;
    let x = 0, height = 0;
    const parts = [];
    for (const svg of charts) {
      const w = Number(svg.getAttribute("width")), h = Number(svg.getAttribute("height"));
      const copy = svg.cloneNode(true);
      copy.setAttribute("x", String(x));
      copy.setAttribute("y", "0");
      parts.push(new XMLSerializer().serializeToString(copy));
      x += w;
      height = Math.max(height, h);
    }
    const text = `<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" ` +
                 `width="${x}" height="${height}" viewBox="0 0 ${x} ${height}">` +
                 `<rect width="100%" height="100%" fill="white"/>${parts.join("")}</svg>`;
    return {text, width: x, height};
  }

  function download(url, filename) {
    const link = element("a", {href: url, download: filename});
    document.body.append(link);
    link.click();
    link.remove();
  }

  const fileStem = (name) =>
    `${report.name || "report"}-${name}${state.problem && !name.startsWith("suite") &&
      !["ranking", "cd", "aggregated", "table"].includes(name) ? "-" + state.problem : ""}`
      .replace(/[^A-Za-z0-9_.@-]+/g, "_");

  function saveSvg(body, name) {
    const svg = combinedSvg(body);
    if (!svg) return;
    const url = URL.createObjectURL(new Blob([svg.text], {type: "image/svg+xml"}));
    download(url, `${fileStem(name)}.svg`);
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  function savePng(body, name) {
    const svg = combinedSvg(body);
    if (!svg) return;
    const scale = 2;
    const image = new Image();
    image.onload = () => {
      const canvas = element("canvas", {width: svg.width * scale, height: svg.height * scale});
      const context = canvas.getContext("2d");
      context.scale(scale, scale);
      context.drawImage(image, 0, 0);
      download(canvas.toDataURL("image/png"), `${fileStem(name)}.png`);
    };
    image.src = "data:image/svg+xml;charset=utf-8," + encodeURIComponent(svg.text);
  }

  // --- charts -----------------------------------------------------------------------------

  const WIDTH = 720, HEIGHT = 380;

  function plot(options) {
    return Plot.plot({
      width: WIDTH,
      height: HEIGHT,
      marginLeft: 70,
      marginRight: 20,
      style: {fontSize: "12px", background: "white"},
      color: colourScale,
      ...options,
    });
  }

  // The scale type for values that may be negative or zero (benchmark functions) as well as the
  // positive costs of the trajectory tasks.
  const valueScale = (values) =>
    values.every((v) => v === null || v > 0) ? "log" : "symlog";

  const shownCells = (cells) => cells.filter((c) => state.shown.has(c.algorithm));
  const problemOf = (label) => report.problems.find((p) => p.label === label);
  const anytimeOf = (label) => anytime && anytime.problems.find((p) => p.label === label);
  const unitOf = (label) => {
    const w = workspaces[label];
    return w && w.unit ? w.unit : null;
  };
  const valueLabel = (label, what) => {
    const unit = unitOf(label);
    return unit ? `${what} F′ (${unit}, penalised cost)` : `${what} f (objective value)`;
  };

  // --- header: the experiment, the algorithm toggles, the problem picker ---------------------

  const page = document.getElementById("page");
  const title = report.name ? `trajbench report: ${report.name}` : "trajbench report";
  page.append(element("h1", {text: title}));
  page.append(element("p", {class: "lead", text:
    `${report.trials} trials from ${report.folder}. A trial succeeds within ` +
    `max(${general(report.options.success_relative, 6)} × |reference|, ` +
    `${general(report.options.success_absolute, 6)}) of the problem's reference value; ` +
    `significance level ${general(report.options.alpha, 6)}.`}));
  if (report.partial) {
    page.append(element("p", {class: "warning", text:
      `Partial folder: ${report.partial}. Every view below shows the trials that are there.`}));
  }

  const toggles = element("div", {class: "toggles", role: "group",
                                   "aria-label": "algorithms shown"});
  toggles.append(element("span", {class: "label", text: "Algorithms:"}));
  for (const algorithm of algorithms) {
    const box = element("input", {type: "checkbox", checked: "", "data-algorithm": algorithm});
    box.addEventListener("change", () => {
      if (box.checked) state.shown.add(algorithm);
      else state.shown.delete(algorithm);
      renderAll();
    });
    const swatch = element("span", {class: "swatch"});
    swatch.style.background = colourOf.get(algorithm);
    toggles.append(element("label", {class: "toggle"}, box, swatch,
                           document.createTextNode(algorithm + (yours.has(algorithm) ? " (yours)" : ""))));
  }
  const setAll = (on) => {
    for (const box of toggles.querySelectorAll("input")) {
      box.checked = on;
      if (on) state.shown.add(box.dataset.algorithm);
      else state.shown.delete(box.dataset.algorithm);
    }
    renderAll();
  };
  toggles.append(element("button", {type: "button", text: "all", onclick: () => setAll(true)}),
                 element("button", {type: "button", text: "none", onclick: () => setAll(false)}));
  page.append(element("div", {class: "bar"}, toggles));

  // --- overview: the suite's ranking or the experiment's table, CD diagram, aggregated ECDF ---

  const overview = element("section", {class: "group", id: "overview"},
                           element("h2", {text: suite ? `Suite ${suite.spec_name}` : "Overview"}));
  page.append(overview);

  // A sortable table: columns [{name, value(row), text(row), numeric}]; a click on a header sorts
  // by it, a second click reverses.
  function sortableTable(columns, rows, initial) {
    const table = element("table", {class: "sortable"});
    const head = element("tr");
    const body = element("tbody");
    let sortBy = initial, descending = false;
    const fill = () => {
      const sorted = [...rows];
      if (sortBy !== null) {
        const column = columns[sortBy];
        sorted.sort((a, b) => {
          const x = column.value(a), y = column.value(b);
          const order = column.numeric ? (x ?? Infinity) - (y ?? Infinity)
                                       : String(x).localeCompare(String(y));
          return descending ? -order : order;
        });
      }
      body.replaceChildren(...sorted.map((row) => {
        const tr = element("tr");
        if (row.marked) tr.className = "marked";
        for (const column of columns) {
          tr.append(element("td", {class: column.numeric ? "number" : "", text: column.text(row)}));
        }
        return tr;
      }));
      columns.forEach((column, i) => {
        head.children[i].setAttribute("aria-sort", i === sortBy
                                      ? (descending ? "descending" : "ascending") : "none");
      });
    };
    columns.forEach((column, i) => {
      head.append(element("th", {scope: "col", title: "sort", text: column.name, onclick: () => {
        descending = sortBy === i ? !descending : false;
        sortBy = i;
        fill();
      }}));
    });
    table.append(element("thead", {}, head), body);
    fill();
    return table;
  }

  if (suite) {
    addView(overview, "ranking", "Ranking over all instances",
      "Mean rank: the rank (1 = best) by median final value on each instance, averaged " +
      "(Friedman); mean trial AUC: area under each trial's ECDF of targets against log " +
      "evaluations, 0 to 1, larger is better; median gap: median of the cells' median " +
      "(f − UB) / UB; success rate: share of trials within the tolerance of the UB; solved: " +
      "instances where the best trial is. Click a column to sort.",
      (view) => {
        const rows = suite.overall.algorithms.filter((r) => state.shown.has(r.algorithm))
          .map((r) => ({...r, marked: yours.has(r.algorithm)}));
        const count = suite.instances.filter((i) => i.reference).length;
        const table = sortableTable([
          {name: "algorithm", value: (r) => r.algorithm, text: (r) => r.algorithm +
            (r.marked ? " (yours)" : "")},
          {name: "mean rank", numeric: true, value: (r) => r.mean_rank,
           text: (r) => fixed(r.mean_rank, 2)},
          {name: "mean trial AUC", numeric: true, value: (r) => -r.mean_auc,
           text: (r) => fixed(r.mean_auc, 3)},
          {name: "median gap", numeric: true, value: (r) => r.median_gap,
           text: (r) => exponential(r.median_gap, 2)},
          {name: "success rate", numeric: true, value: (r) => -r.success_rate,
           text: (r) => `${(100 * r.success_rate).toFixed(0)} %`},
          {name: "solved", numeric: true, value: (r) => -r.solved,
           text: (r) => `${r.solved} of ${count}`},
        ], rows, 1);
        show(view, [table], rows.length);
        if (report.partial) say(view, `Over the trials there are: ${report.partial}.`);
      }, false);
  } else {
    addView(overview, "table", "Median final value per problem",
      "The median over trials of the best value each trial reached (lower is better), per " +
      "problem and algorithm, with the algorithm's mean rank over the problems when there are " +
      "two or more. Click a column to sort.",
      (view) => {
        const shown = algorithms.filter((a) => state.shown.has(a));
        const rankOf = new Map();
        if (report.across) {
          report.across.algorithms.forEach((a, i) => rankOf.set(a, report.across.mean_ranks[i]));
        }
        const rows = shown.map((a) => ({algorithm: a, marked: yours.has(a)}));
        const columns = [{name: "algorithm", value: (r) => r.algorithm, text: (r) => r.algorithm}];
        if (report.across) {
          columns.push({name: "mean rank", numeric: true, value: (r) => rankOf.get(r.algorithm),
                        text: (r) => rankOf.has(r.algorithm) ? fixed(rankOf.get(r.algorithm), 3) : "-"});
        }
        for (const problem of report.problems) {
          const median = (r) => {
            const cell = problem.cells.find((c) => c.algorithm === r.algorithm);
            return cell ? cell.median : undefined;
          };
          columns.push({name: problem.label, numeric: true, value: median,
                        text: (r) => median(r) === undefined ? "-" : number(median(r))});
        }
        show(view, [sortableTable(columns, rows, report.across ? 1 : null)], rows.length);
        if (report.partial) say(view, `Over the trials there are: ${report.partial}.`);
      }, false);
  }

  addView(overview, "cd", "Critical-difference diagram",
    "Mean rank over the problems by median final value (1 = best, to the left); algorithms " +
    "joined by a bar are not significantly different by the Nemenyi test, whose critical " +
    "difference (CD) the scale bar shows.",
    (view) => {
      const across = report.across;
      if (!across || across.critical_difference === null) {
        show(view, [], 0);
        say(view, `No critical-difference diagram: ${report.across_note ||
          "no Nemenyi critical difference for this folder"}.`);
        return;
      }
      const cd = across.critical_difference;
      const ranked = across.algorithms.map((a, i) => ({algorithm: a, rank: across.mean_ranks[i]}))
        .sort((x, y) => x.rank - y.rank);
      // Cliques: maximal runs of the rank order whose spread is below CD (Demšar 2006).
      const cliques = [];
      for (let i = 0; i < ranked.length; ++i) {
        let j = i;
        while (j + 1 < ranked.length && ranked[j + 1].rank - ranked[i].rank < cd) ++j;
        if (j > i && !(cliques.length && cliques[cliques.length - 1][1] >= j)) cliques.push([i, j]);
      }
      const shown = ranked.filter((r) => state.shown.has(r.algorithm));
      const k = across.algorithms.length;
      // The better half labelled on the left, the rest on the right, each one line lower than
      // the one before it.
      const half = Math.ceil(ranked.length / 2);
      const rows = ranked.map((r, i) => ({...r, left: i < half, y: -1 - (i < half ? i : ranked.length - 1 - i),
                                          end: i < half ? 0.5 : k + 0.5}))
        .filter((r) => state.shown.has(r.algorithm));
      const bars = cliques.map(([i, j], n) => ({from: ranked[i].rank, to: ranked[j].rank,
                                               y: 0.35 + 0.25 * n}));
      const top = 0.6 + 0.25 * bars.length;
      const chart = plot({
        height: 120 + 26 * half,
        marginLeft: 110, marginRight: 110,
        x: {domain: [0.5, k + 0.5], label: "mean rank (1 = best; no unit) →", axis: "top",
            ticks: d3.range(1, k + 1), tickFormat: "d"},
        y: {axis: null, domain: [-1 - half, top + 0.4]},
        marks: [
          Plot.ruleY([0]),
          Plot.link(rows, {x1: "rank", x2: "rank", y1: 0, y2: "y", stroke: "#777"}),
          Plot.link(rows, {x1: "rank", x2: "end", y1: "y", y2: "y", stroke: "algorithm"}),
          Plot.dot(rows, {x: "rank", y: 0, fill: "algorithm", r: 4}),
          Plot.text(rows, {x: "end", y: "y", text: (r) => `${r.algorithm} (${fixed(r.rank, 2)})`,
                           textAnchor: "end", dx: -4, filter: (r) => r.left}),
          Plot.text(rows, {x: "end", y: "y", text: (r) => `${r.algorithm} (${fixed(r.rank, 2)})`,
                           textAnchor: "start", dx: 4, filter: (r) => !r.left}),
          Plot.link(bars, {x1: "from", x2: "to", y1: "y", y2: "y", strokeWidth: 4, stroke: "black"}),
          Plot.link([{x1: 1, x2: 1 + cd}], {x1: "x1", x2: "x2", y1: top, y2: top, strokeWidth: 2}),
          Plot.text([{x: 1 + cd / 2}], {x: "x", y: top, dy: -8,
                                       text: () => `CD = ${fixed(cd, 3)} (α ${across.alpha})`}),
        ],
      });
      show(view, [chart], rows.length);
      if (shown.length < ranked.length) {
        say(view, "The ranks are over every algorithm; the hidden ones are only not drawn.");
      }
    });

  addView(overview, "aggregated", "Aggregated ECDF",
    "The share of (trial, target) pairs reached within a budget of evaluations per dimension, " +
    "averaged over the problems (each weighted equally); higher and further left is better.",
    (view) => {
      if (!anytime) {
        show(view, [], 0);
        say(view, `No anytime analysis: ${report.anytime_note ||
          "the report ran with --no-anytime, or the folder has no traces"}.`);
        return;
      }
      const rows = [];
      const shown = anytime.aggregated.filter((a) => state.shown.has(a.algorithm));
      for (const a of shown) {
        for (const [x, y] of a.ecdf) rows.push({algorithm: a.algorithm, x, y});
      }
      const chart = plot({
        x: {type: "log", label: "budget (evaluations / dimension) →"},
        y: {domain: [0, 1], label: "↑ share of (trial, target) pairs reached (0 to 1)", grid: true},
        marks: [Plot.line(rows, {x: "x", y: "y", stroke: "algorithm", curve: "step-after"})],
      });
      show(view, [chart], shown.length);
    });

  // --- one problem ----------------------------------------------------------------------------

  const single = element("section", {class: "group", id: "problem"});
  const picker = element("select", {id: "problem-select", "aria-label": "problem"});
  for (const problem of report.problems) {
    picker.append(element("option", {value: problem.label, text: problem.label}));
  }
  picker.addEventListener("change", () => {
    state.problem = picker.value;
    state.targets = null;
    renderAll();
  });
  single.append(element("h2", {}, document.createTextNode("Problem "), picker));
  const problemLead = element("p", {class: "lead"});
  single.append(problemLead);
  page.append(single);

  addView(single, "cells", "Final values",
    "Per algorithm, the best value each trial reached (lower is better): mean, standard " +
    "deviation, median, quartiles, best and worst over trials; feasible and success shares; the " +
    "gaps (f − UB) / UB of the median and the best to the reference, where there is one; the " +
    "mark against the problem's best algorithm (two-sided Mann-Whitney, Holm-adjusted). Click a " +
    "column to sort.",
    (view) => {
      const problem = problemOf(state.problem);
      const ref = problem.reference;
      problemLead.textContent = `Reference value ${number(problem.reference_value)} (` +
        `${problem.reference_source === "reference" ? "the UB of the problem's reference" :
          problem.reference_source === "best_known" ? "the best-known value" :
          "the best value found in this folder"}${ref ? `; bracket ${number(ref.lb)} to ` +
          `${number(ref.ub)}` : ""}); lowest median: ${problem.best_algorithm}.`;
      const rows = shownCells(problem.cells).map((c) => ({...c, marked: yours.has(c.algorithm)}));
      const columns = [
        {name: "algorithm", value: (c) => c.algorithm, text: (c) => c.algorithm},
        {name: "n", numeric: true, value: (c) => c.n, text: (c) => String(c.n)},
        ...["mean", "stddev", "median", "q1", "q3", "min", "max"].map((key) => ({
          name: {stddev: "std", min: "best", max: "worst"}[key] || key, numeric: true,
          value: (c) => c[key], text: (c) => number(c[key])})),
        {name: "feasible", numeric: true, value: (c) => -c.feasibility_rate,
         text: (c) => percent(c.feasibility_rate)},
        {name: "success", numeric: true, value: (c) => -c.success_rate,
         text: (c) => percent(c.success_rate)},
        {name: "evaluations", numeric: true, value: (c) => c.mean_evaluations,
         text: (c) => c.mean_evaluations.toFixed(0)},
        {name: "seconds", numeric: true, value: (c) => c.mean_seconds,
         text: (c) => c.mean_seconds.toFixed(3)},
        ...(ref ? [{name: "median gap", numeric: true, value: (c) => c.gap_median,
                    text: (c) => exponential(c.gap_median, 3)},
                   {name: "best gap", numeric: true, value: (c) => c.gap_best,
                    text: (c) => exponential(c.gap_best, 3)}] : []),
        {name: "vs best", value: (c) => c.versus_best,
         text: (c) => ({best: "best", worse: "worse", not_significant: "~"}[c.versus_best] ||
                       c.versus_best)},
      ];
      show(view, [sortableTable(columns, rows, null)], rows.length);
      const failed = problem.cells.filter((c) => c.failed > 0);
      if (failed.length) {
        say(view, `Failed trials (kept in the statistics at the best value they reached): ` +
          failed.map((c) => `${c.algorithm} ${c.failed}`).join(", ") + ".");
      }
    }, false);

  // The target-range selector of the ECDF view: two sliders over the problem's targets.
  const rangeFrom = element("input", {type: "range", min: "0", step: "1", id: "target-from",
                                      "aria-label": "easiest target"});
  const rangeTo = element("input", {type: "range", min: "0", step: "1", id: "target-to",
                                    "aria-label": "hardest target"});
  const rangeText = element("span", {class: "range-text"});
  const onRange = (moved) => {
    let from = Number(rangeFrom.value), to = Number(rangeTo.value);
    if (from > to) {
      if (moved === rangeFrom) to = from; else from = to;
      rangeFrom.value = String(from);
      rangeTo.value = String(to);
    }
    state.targets = [from, to];
    renderView("ecdf");
  };
  rangeFrom.addEventListener("input", () => onRange(rangeFrom));
  rangeTo.addEventListener("input", () => onRange(rangeTo));

  // The ECDF over targets [from, to] of one cell at budgets `budgets`: the share of its
  // (trial, target) pairs whose runtime is at most the budget.
  function ecdfOver(cell, from, to, budgets) {
    const reached = [];
    for (const runtimes of cell.runtimes) {
      for (let k = from; k <= to; ++k) if (runtimes[k] >= 0) reached.push(runtimes[k]);
    }
    reached.sort((a, b) => a - b);
    const pairs = cell.runtimes.length * (to - from + 1);
    return budgets.map((b) => ({budget: b, fraction: pairs ? d3.bisectRight(reached, b) / pairs : 0}));
  }

  const targetText = (problem, k) => {
    const delta = anytime.targets.kind === "relative" ? anytime.targets.values[k] : null;
    return delta !== null && delta !== undefined
      ? `Δ ${general(delta, 3)} (f ≤ ${general(problem.targets[k], 7)})`
      : `f ≤ ${general(problem.targets[k], 7)}`;
  };

  addView(single, "ecdf", "ECDF of runtimes",
    "The share of (trial, target) pairs whose target the trial reached within a budget of " +
    "evaluations, over the targets chosen below (relative targets: f ≤ f_ref + Δ |f_ref|); " +
    "higher and further left is better.",
    (view) => {
      const problem = anytimeOf(state.problem);
      if (!problem) {
        show(view, [], 0);
        say(view, anytime ? "No anytime analysis for this problem." :
          `No anytime analysis: ${report.anytime_note ||
            "the report ran with --no-anytime, or the folder has no traces"}.`);
        return;
      }
      const last = problem.targets.length - 1;
      rangeFrom.max = rangeTo.max = String(last);
      if (!state.targets) state.targets = [0, last];
      const [from, to] = state.targets;
      rangeFrom.value = String(from);
      rangeTo.value = String(to);
      rangeText.textContent = `targets ${from + 1} to ${to + 1} of ${last + 1}: ` +
        `${targetText(problem, from)} to ${targetText(problem, to)}`;
      const rows = [];
      const cells = shownCells(problem.cells);
      for (const cell of cells) {
        for (const point of ecdfOver(cell, from, to, cell.ecdf.map((p) => p[0]))) {
          rows.push({algorithm: cell.algorithm, ...point});
        }
      }
      const chart = plot({
        x: {type: "log", label: "budget (evaluations) →"},
        y: {domain: [0, 1], label: "↑ share of (trial, target) pairs reached (0 to 1)", grid: true},
        marks: [Plot.line(rows, {x: "budget", y: "fraction", stroke: "algorithm",
                                 curve: "step-after"})],
      });
      const controls = element("div", {class: "range"},
                               element("label", {}, document.createTextNode("easiest "), rangeFrom),
                               element("label", {}, document.createTextNode("hardest "), rangeTo),
                               rangeText);
      show(view, [controls, chart], cells.length);
    });

  addView(single, "ert", "ERT against target",
    "Expected running time: the evaluations all trials spent until they reached the target " +
    "(or in all, when they did not) divided by the trials that reached it; the band is its " +
    "bootstrap percentile interval. Lower is better; a target no trial reached has no point.",
    (view) => {
      const problem = anytimeOf(state.problem);
      if (!problem) {
        show(view, [], 0);
        say(view, `No anytime analysis: ${report.anytime_note ||
          "the report ran with --no-anytime, or the folder has no traces"}.`);
        return;
      }
      const relative = anytime.targets.kind === "relative";
      const rows = [];
      const cells = shownCells(problem.cells);
      for (const cell of cells) {
        for (const e of cell.ert) {
          rows.push({algorithm: cell.algorithm, x: relative ? e.delta : e.target, ert: e.ert,
                     low: e.ci_low, high: e.ci_high});
        }
      }
      const finite = rows.filter((r) => r.ert !== null);
      const chart = plot({
        x: relative ? {type: "log", reverse: true, label: "target Δ (relative to f_ref; harder to the right) →"}
                    : {label: "target f (objective value; harder to the right) →", reverse: true},
        y: {type: "log", label: "↑ ERT (evaluations)", grid: true},
        marks: [
          Plot.areaY(rows, {x: "x", y1: "low", y2: "high", fill: "algorithm", fillOpacity: 0.15,
                            z: "algorithm", defined: (r) => r.low !== null && r.high !== null}),
          Plot.line(rows, {x: "x", y: "ert", stroke: "algorithm", z: "algorithm",
                           defined: (r) => r.ert !== null}),
          Plot.dot(finite, {x: "x", y: "ert", fill: "algorithm", r: 2}),
        ],
      });
      show(view, [chart], cells.length);
      if (!finite.length) say(view, "No trial reached any target: no ERT is finite.");
    });

  addView(single, "fixed-budget", "Fixed-budget values",
    "The best-so-far value over trials after a fixed share of the problem's budget B: median " +
    "(dot) and interquartile range (bar). Lower is better.",
    (view) => {
      const problem = anytimeOf(state.problem);
      if (!problem) {
        show(view, [], 0);
        say(view, `No anytime analysis: ${report.anytime_note ||
          "the report ran with --no-anytime, or the folder has no traces"}.`);
        return;
      }
      const rows = [];
      const cells = shownCells(problem.cells);
      for (const cell of cells) {
        for (const row of cell.fixed_budget) rows.push({algorithm: cell.algorithm, ...row});
      }
      const values = rows.flatMap((r) => [r.median, r.q1, r.q3]);
      const chart = plot({
        x: {type: "log", label: "budget (evaluations) →"},
        y: {type: valueScale(values), label: `↑ ${valueLabel(state.problem, "best-so-far")}`,
            grid: true},
        marks: [
          Plot.ruleX(rows.filter((r) => r.q1 !== null && r.q3 !== null),
                     {x: "evaluations", y1: "q1", y2: "q3", stroke: "algorithm", strokeWidth: 3,
                      strokeOpacity: 0.5}),
          Plot.line(rows, {x: "evaluations", y: "median", stroke: "algorithm", z: "algorithm",
                           defined: (r) => r.median !== null, strokeOpacity: 0.6}),
          Plot.dot(rows.filter((r) => r.median !== null),
                   {x: "evaluations", y: "median", fill: "algorithm", r: 3.5}),
        ],
      });
      show(view, [chart], cells.length);
    });

  addView(single, "convergence", "Convergence",
    "The best-so-far value against evaluations: the median over trials (line) and the " +
    "interquartile range (band); the dashed line is the problem's reference value. Lower is " +
    "better.",
    (view) => {
      const curves = (report.convergence || []).filter((c) => c.problem === state.problem &&
                                                           state.shown.has(c.algorithm));
      const rows = [];
      for (const curve of curves) {
        curve.evaluations.forEach((x, i) => rows.push({algorithm: curve.algorithm, x,
          median: curve.median[i], q1: curve.q1[i], q3: curve.q3[i]}));
      }
      const drawn = rows.filter((r) => r.median !== null);
      if (curves.length && !drawn.length) {
        show(view, [], 0);
        say(view, "No convergence curve: the trials have no trace (best-so-far values).");
        return;
      }
      const problem = problemOf(state.problem);
      const values = rows.flatMap((r) => [r.median, r.q1, r.q3]).concat([problem.reference_value]);
      const chart = plot({
        x: {type: "log", label: "evaluations →"},
        y: {type: valueScale(values), label: `↑ ${valueLabel(state.problem, "best-so-far")}`,
            grid: true},
        marks: [
          Plot.areaY(rows, {x: "x", y1: "q1", y2: "q3", fill: "algorithm", fillOpacity: 0.15,
                            z: "algorithm", defined: (r) => r.q1 !== null && r.q3 !== null}),
          Plot.line(rows, {x: "x", y: "median", stroke: "algorithm", z: "algorithm",
                           defined: (r) => r.median !== null}),
          problem.reference_value !== null
            ? Plot.ruleY([problem.reference_value], {strokeDasharray: "5,4", stroke: "black"}) : null,
        ],
      });
      show(view, [chart], curves.length);
    });

  addView(single, "finals", "Final value per trial",
    "Each trial's final best value (dot), one column per algorithm, with the median (tick) and " +
    "the reference value (dashed). Lower is better.",
    (view) => {
      const problem = problemOf(state.problem);
      const cells = shownCells(problem.cells);
      const rows = [];
      let missing = 0;
      for (const cell of cells) {
        if (!cell.final_values) { missing += 1; continue; }
        cell.final_values.forEach((v, trial) => {
          if (v !== null) rows.push({algorithm: cell.algorithm, trial, value: v});
        });
      }
      const values = rows.map((r) => r.value).concat([problem.reference_value]);
      const chart = plot({
        x: {domain: cells.map((c) => c.algorithm), label: "algorithm", padding: 0.3},
        y: {type: valueScale(values), label: `↑ ${valueLabel(state.problem, "final")}`,
            grid: true},
        marks: [
          Plot.dot(rows, {x: "algorithm", y: "value", stroke: "algorithm", r: 3,
                          title: (r) => `${r.algorithm}, trial ${r.trial}: ${number(r.value)}`}),
          Plot.tickY(cells.filter((c) => c.median !== null),
                     {x: "algorithm", y: "median", stroke: "black", strokeWidth: 2}),
          problem.reference_value !== null
            ? Plot.ruleY([problem.reference_value], {strokeDasharray: "5,4"}) : null,
        ],
      });
      show(view, [chart], cells.length - missing);
      const infinite = cells.reduce((n, c) => n + (c.final_values || []).filter((v) => v === null).length, 0);
      if (infinite) say(view, `${infinite} trials ended without a finite value and are not drawn.`);
    });

  addView(single, "workspace", "Best trajectories over the workspace",
    "Each algorithm's best trial as a polyline from start to end over the task's cell set " +
    "(light: in the set; dark: outside it; a 3D task as its three axis-plane projections, the " +
    "shade the share of the cells behind a pixel that are in the set). Dashed: infeasible.",
    (view) => {
      const w = workspaces[state.problem];
      if (!w || w.note) {
        show(view, [], 0);
        say(view, `No workspace view: ${w ? w.note : "this folder's report has no workspace data"}.`);
        return;
      }
      // Cartesian tasks (mm) by their axes; joint or other spaces by coordinate index.
      const names = w.unit === "mm" ? ["x", "y", "z"] : ["q₁", "q₂", "q₃"];
      const trajectories = w.trajectories.filter((t) => state.shown.has(t.algorithm));
      const charts = w.rasters.map((raster) => {
        const bytes = Uint8Array.from(atob(raster.pixels), (c) => c.charCodeAt(0));
        // Rows come from the lowest coordinate up; the image's first row is its top.
        const top = new Array(bytes.length);
        for (let j = 0; j < raster.height; ++j) {
          for (let i = 0; i < raster.width; ++i) {
            top[(raster.height - 1 - j) * raster.width + i] = bytes[j * raster.width + i];
          }
        }
        const shade = d3.interpolateRgb("#5e5e5e", "#f3f3f3");
        const [u, v] = raster.axes;
        const lines = [];
        for (const t of trajectories) {
          t.vertices.forEach((vertex, index) => lines.push({algorithm: t.algorithm, index,
            x: vertex[u], y: vertex[v], feasible: t.feasible}));
        }
        const side = w.rasters.length > 1 ? 300 : 560;
        const ratio = (raster.y[1] - raster.y[0]) / (raster.x[1] - raster.x[0]);
        return plot({
          width: side + 90,
          height: Math.max(160, Math.min(640, side * ratio)) + 60,
          marginLeft: 60,
          x: {domain: raster.x, label: `${names[u]} (${w.unit}) →`},
          y: {domain: raster.y, label: `↑ ${names[v]} (${w.unit})`},
          marks: [
            Plot.raster(top, {width: raster.width, height: raster.height,
                              x1: raster.x[0], x2: raster.x[1], y1: raster.y[1], y2: raster.y[0],
                              fill: (d) => shade(d / 255), imageRendering: "pixelated"}),
            Plot.line(lines.filter((l) => l.feasible), {x: "x", y: "y", z: "algorithm",
                                                        stroke: "algorithm", strokeWidth: 2}),
            Plot.line(lines.filter((l) => !l.feasible), {x: "x", y: "y", z: "algorithm",
                                                         stroke: "algorithm", strokeWidth: 2,
                                                         strokeDasharray: "6,4"}),
            Plot.dot(lines, {x: "x", y: "y", fill: "algorithm", r: 2.5}),
          ],
        });
      });
      show(view, charts, trajectories.length);
      const notes = [];
      const coarser = Object.entries(w.coarser || {});
      if (coarser.length) {
        notes.push(`The cell set is drawn as rebuilt with coarser cells (${coarser.map(([name, [spec, drawn]]) =>
          `${name} ${general(drawn, 4)} for the cost's ${general(spec, 4)}`).join(", ")}): its ` +
          "edges are approximate; feasibility is the trials' own.");
      }
      const missing = algorithms.filter((a) => state.shown.has(a) &&
                                          !w.trajectories.some((t) => t.algorithm === a));
      if (missing.length) notes.push(`No trial with a finite value to draw: ${missing.join(", ")}.`);
      say(view, notes.join(" "));
    });

  renderAll();
  // For the page's browser test (tests/web/report_page_test.mjs) and anyone at the console.
  window.trajbenchPage = {state, ecdfOver, renderAll};
  document.body.dataset.ready = "true";
})();
