site_name: pgagen
site_description: Derive, simplify, emit and verify Plane-based Geometric Algebra kernels
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
  - pymdownx.superfences
validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Using pgagen:
      - The command line: cli.md
      - Spec files: spec.md
      - The expression language: expressions.md
      - Derivative kernels: jacobians.md
      - Kinds: kinds.md
      - Operations and functions: ops.md
      - Kernel forms: forms.md
      - Outputs: outputs.md
  - Conventions: conventions.md
  - Profiles: profiles.md
  - Verification: verification.md
  - Benchmarks: benchmarks.md
  - The playground and HTTP API: playground.md
  - The service: service.md
  - Architecture: architecture.md
  - Design: design.md
