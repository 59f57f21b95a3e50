# The user guide: `make docs` builds it into build/docs (mkdocs build --strict), `make
# docs-check` opens every page in headless Chromium. Debian's mkdocs, its built-in theme.
site_name: trajbench
site_description: Benchmarking optimisation algorithms on robot trajectory planning
docs_dir: docs
site_dir: build/docs
use_directory_urls: false
strict: true
theme:
  name: mkdocs
  highlightjs: false
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
nav:
  - Home: index.md
  - Installing: installing.md
  - User guide:
      - The tasks: tasks.md
      - Running experiments: experiments.md
      - Reports and statistics: reports.md
      - The suite: suite.md
      - Where does my algorithm stand?: where-it-stands.md
      - Reference optima: references.md
      - Algorithms: algorithms.md
      - Sampling-based planners: planners.md
      - Adding an algorithm: adding-an-algorithm.md
      - Regression tracking: regression-tracking.md
      - Scale-out: scale-out.md
      - Contained trials: contained-trials.md
      - Python: python.md
      - Performance: performance.md
      - COCO and IOHanalyzer: coco-ioh.md
  - Formats:
      - The result folder: result-format.md
      - The external protocol: external-protocol.md
  - Reference:
      - Command line: reference/cli.md
      - Problems: reference/problems.md
      - Algorithms: reference/algorithms.md
      - Spec fields: reference/spec.md
  - Contributing:
      - Architecture: architecture.md
      - Testing and fuzzing: testing-and-fuzzing.md
  - Changelog: changelog.md
