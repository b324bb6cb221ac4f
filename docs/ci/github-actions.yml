# An example GitHub Actions workflow (not run by this repository's CI): build gyrophase on
# Debian 12, check a golden set of figures, and publish the results where GitHub shows them.
#   - the JUnit XML (gyrophase check --junit) as the job's test report,
#   - the self-contained HTML report of the failing cases (--report --failures-only) and the
#     JSON summary as an artifact.
# Copy it to .github/workflows/figures.yml and point MANIFEST at your golden set.
name: figures
on: [push, pull_request]
env:
  MANIFEST: tests/regress/golden/figures.toml
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Build (installs the Debian packages it needs)
        run: bash scripts/dev.sh run --version
      - name: Check the golden set
        # A runner with another Mesa, LLVM or FreeType has no baseline: --allow-new-env lets it
        # pass while the report shows the images for review.
        run: >
          ./build/release/src/cli/gyrophase check "$MANIFEST" --allow-new-env
          --report figure-report --failures-only
          --junit figure-check.xml --summary figure-check.json
      - name: Publish the test report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: figure-check.xml
      - name: Upload the figure report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: figure-report
          path: |
            figure-report/
            figure-check.json
