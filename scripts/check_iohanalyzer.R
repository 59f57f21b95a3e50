# Loads an `trajbench export-ioh` folder with IOHanalyzer's own reader and compares what it
# computes with trajbench's report.json (docs/coco-ioh.md, "The check against IOHanalyzer").
#
#   Rscript scripts/check_iohanalyzer.R IOHANALYZER_CHECKOUT EXPORT_DIR RESULT_DIR REPORT_JSON
#
# IOHANALYZER_CHECKOUT: a checkout of github.com/IOHprofiler/IOHanalyzer (its R/ and src/ are
# sourced unchanged; nothing of it is installed). Needs R with data.table, reshape2, magrittr,
# dplyr, rjson, stringi and Rcpp (Debian: r-base-core r-base-dev r-cran-data.table
# r-cran-reshape2 r-cran-magrittr r-cran-dplyr r-cran-rjson r-cran-stringi r-cran-rcpp).
# Exit 1 when a number that both define the same way differs, or a seed does not read back.

args <- commandArgs(trailingOnly = TRUE)
if (length(args) != 4) {
  cat("usage: Rscript check_iohanalyzer.R IOHANALYZER_CHECKOUT EXPORT_DIR RESULT_DIR",
      "REPORT_JSON\n")
  quit(status = 2)
}
ioh <- args[1]; export_dir <- args[2]; result_dir <- args[3]; report_path <- args[4]

# IOHanalyzer's namespace imports, in its NAMESPACE's order of precedence: dcast is reshape2's,
# melt and the rest data.table's, %>% magrittr's.
suppressPackageStartupMessages({
  library(reshape2)
  library(data.table)
  library(magrittr)
  library(rjson)
  library(stringi)
})
dcast <- reshape2::dcast
acast <- reshape2::acast
mutate <- dplyr::mutate
for (f in c("IOHanalyzer.R", "stats.R", "DataSet.R", "DataSetList.R", "readFiles.R")) {
  source(file.path(ioh, "R", f))
}
.onLoad(NULL, NULL)
for (f in c("align.cc", "read.cc")) Rcpp::sourceCpp(file.path(ioh, "src", f))

failures <- 0
fail <- function(...) {
  cat("FAIL:", ..., "\n")
  failures <<- failures + 1
}

# 1. DataSetList loads the folder: one DataSet per algorithm x problem.
# (reshape2's dcast calls min() on an empty vector to find its fill value, which warns once per
# data set; the warnings say nothing about the data.)
dsl <- suppressWarnings(DataSetList(export_dir, verbose = FALSE))
meta_files <- scan_index_file(export_dir)
cat(sprintf("DataSetList: %d data sets from %d meta files; format %s\n", length(dsl),
            length(meta_files), check_format(export_dir)))
if (length(dsl) != length(meta_files)) fail("not one data set per meta file")

report <- fromJSON(file = report_path)
problems <- report$anytime$problems

# 2. Seeds: the meta data as the reader parses it (rjson), against trials.jsonl as text (a JSON
# parser would round the 64-bit seeds to doubles).
lines <- readLines(file.path(result_dir, "trials.jsonl"))
field <- function(line, name, pattern) {
  sub(paste0('.*"', name, '":', pattern, '.*'), "\\1", line)
}
trial_key <- paste(sapply(lines, field, "problem", '"([^"]*)"'),
                   sapply(lines, field, "algorithm", '"([^"]*)"'),
                   sapply(lines, field, "trial", "([0-9]+)"))
trial_seed <- setNames(sapply(lines, field, "seed", "([0-9]+)"), trial_key)
seeds <- 0
above_2_53 <- 0
for (file in meta_files) {
  meta <- fromJSON(file = file)
  for (run in meta$scenarios[[1]]$runs) {
    key <- paste(meta$function_name, meta$algorithm$name, run$trial)
    if (!identical(run$seed, unname(trial_seed[key]))) {
      fail("seed of", key, ":", run$seed, "read back, trials.jsonl has", trial_seed[key])
    }
    seeds <- seeds + 1
    if (as.numeric(run$seed) > 2^53) above_2_53 <- above_2_53 + 1
  }
}
cat(sprintf("seeds: %d read back exactly by rjson::fromJSON (%d of them above 2^53)\n", seeds,
            above_2_53))
info <- read_index_file(meta_files[1])[[1]]
cat("run attributes the reader keeps in its index entry:",
    paste(intersect(c("seed", "trial", "termination", "gap"), names(info)), collapse = ", "),
    "(none: it drops them)\n")

# 3. ERT and successes per target; 4. ECDF at report.json's budgets.
ert_max <- 0; ert_n <- 0; ert_sp_n <- 0; ert_sp_differ <- 0; ert_sp_max <- 0
succ_n <- 0; fb_n <- 0; lengths_differ <- 0; ecdf_max <- 0; ecdf_n <- 0; ecdf_strict_max <- 0
for (ds in dsl) {
  p <- Filter(function(p) p$label == attr(ds, "funcName"), problems)[[1]]
  cell <- Filter(function(c) c$algorithm == attr(ds, "algId"), p$cells)[[1]]
  meta <- fromJSON(file = Filter(function(f) {
    m <- fromJSON(file = f)
    m$function_name == p$label && m$algorithm$name == cell$algorithm
  }, meta_files)[[1]])
  own_length <- sapply(meta$scenarios[[1]]$runs, function(r) r$evals)
  lengths_differ <- lengths_differ + (length(unique(own_length)) > 1)
  targets <- sapply(cell$ert, function(e) e$target)
  ours <- sapply(cell$ert, function(e) if (is.null(e$ert)) Inf else e$ert)
  successes <- sapply(cell$ert, function(e) e$successes)
  # IOHanalyzer's own ERT (its SP: an unsuccessful run counts as the longest run of the set).
  sp <- as.numeric(get_ERT(ds, targets)$ERT)
  summary <- get_RT_summary(ds, targets)
  # Its runtimes with each unsuccessful run at its own length (COCO's and trajbench's rule).
  rt <- as.matrix(get_RT_sample(ds, targets, output = "wide")[, -(1:2)])
  for (i in seq_along(targets)) {
    reached <- !is.na(rt[i, ])
    own <- if (any(reached)) (sum(rt[i, reached]) + sum(own_length[!reached])) / sum(reached)
           else Inf
    if (is.finite(ours[i]) != is.finite(own) ||
        (is.finite(own) && abs(own - ours[i]) > 1e-9 * ours[i])) {
      fail(p$label, cell$algorithm, "target", targets[i], "ERT", own, "trajbench", ours[i])
    }
    if (is.finite(own)) ert_max <- max(ert_max, abs(own - ours[i]) / ours[i])
    ert_n <- ert_n + 1
    if (summary$runs[i] != successes[i]) {
      fail(p$label, cell$algorithm, "target", targets[i], "successes", summary$runs[i])
    }
    succ_n <- succ_n + 1
    # IOHanalyzer's SP rule from the same runtimes: the longest run for every unsuccessful one.
    longest <- if (any(reached)) (sum(rt[i, reached]) + sum(!reached) * max(own_length)) /
                                 sum(reached) else Inf
    if (is.finite(sp[i]) != is.finite(longest) ||
        (is.finite(sp[i]) && abs(sp[i] - longest) > 1e-9 * longest)) {
      fail(p$label, cell$algorithm, "target", targets[i], "get_ERT", sp[i], "longest-run rule",
           longest)
    }
    if (is.finite(sp[i])) {
      ert_sp_n <- ert_sp_n + 1
      rel <- abs(sp[i] - ours[i]) / ours[i]
      if (rel > 1e-12) ert_sp_differ <- ert_sp_differ + 1
      ert_sp_max <- max(ert_sp_max, rel)
    }
  }
  # ECDF: best-so-far of each run at each budget (IOHanalyzer's get_FV_sample), the fraction of
  # (run, target) pairs at or below the target; IOHanalyzer's ECDF plot counts f < target.
  budgets <- sapply(cell$ecdf, function(e) e[[1]])
  fv <- as.matrix(get_FV_sample(ds, budgets, output = "wide")[, -(1:2)])
  for (j in seq_along(budgets)) {
    f <- fv[j, ]
    frac <- mean(sapply(targets, function(t) mean(!is.na(f) & f <= t)))
    strict <- mean(sapply(targets, function(t) mean(!is.na(f) & f < t)))
    d <- abs(frac - cell$ecdf[[j]][[2]])
    if (d > 1e-12) fail(p$label, cell$algorithm, "budget", budgets[j], "ECDF", frac)
    ecdf_max <- max(ecdf_max, d)
    ecdf_strict_max <- max(ecdf_strict_max, abs(strict - cell$ecdf[[j]][[2]]))
    ecdf_n <- ecdf_n + 1
  }
  # 5. Fixed budget: IOHanalyzer's summary of the best-so-far values after each budget (its
  # quantiles are R's type 7, numpy's "linear", as trajbench's).
  for (row in cell$fixed_budget) {
    fs <- get_FV_summary(ds, row$evaluations)
    theirs <- c(fs$median, fs$`25%`, fs$`75%`)
    ours_fb <- c(row$median, row$q1, row$q3)
    if (!isTRUE(all.equal(as.numeric(theirs), ours_fb, tolerance = 1e-14))) {
      fail(p$label, cell$algorithm, "budget", row$evaluations, "median, q1, q3", theirs,
           "trajbench", ours_fb)
    }
    fb_n <- fb_n + 1
  }
}
cat(sprintf(paste0("ERT, unsuccessful runs at their own length, from IOHanalyzer's runtimes: ",
                   "%d targets, largest relative difference %.3g\n"), ert_n, ert_max))
cat(sprintf("successes (get_RT_summary's runs): %d targets compared\n", succ_n))
cat(sprintf(paste0("IOHanalyzer's own ERT (get_ERT): %d finite values, %d differ, largest ",
                   "relative difference %.3g (%d of %d data sets have runs of unequal ",
                   "length); each equals the longest-run rule\n"), ert_sp_n, ert_sp_differ, ert_sp_max, lengths_differ,
            length(dsl)))
cat(sprintf(paste0("ECDF at report.json's budgets (f <= target): %d points, largest ",
                   "difference %.3g; with IOHanalyzer's f < target: %.3g\n"), ecdf_n, ecdf_max,
            ecdf_strict_max))
cat(sprintf("fixed budget (get_FV_summary's median, 25%%, 75%%): %d budgets compared\n", fb_n))
if (failures > 0) {
  cat(failures, "failures\n")
  quit(status = 1)
}
cat("OK\n")
