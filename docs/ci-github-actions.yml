# docs/ci-github-actions.yml — an example GitHub Actions workflow for YOUR library's repository:
# it installs orientcheck from source, builds your gate (orientcheck_add_conformance in your
# CMakeLists.txt, docs/using-orientcheck.md), runs it with --junit and uploads the JUnit XML.
# The job fails when the gate exits non-zero: 1 = a property failed or an accuracy budget was
# exceeded (the log shows the counterexample), 2 = a usage or budgets-file error.
#
# Copy it to .github/workflows/orientcheck.yml and adapt the lines marked "yours".
#
# It runs in a Debian 12 (bookworm) container: orientcheck is built and tested with bookworm's
# packages (GCC 12, CMake 3.25, RapidCheck, Boost 1.74, MPFR/MPFI, CLI11, fmt 9, toml11 3.7),
# and installs every dependency with apt-get, as root, inside the container.
name: orientcheck gate

on:
  push:
  pull_request:

env:
  ORIENTCHECK_GIT_URL: https://example.invalid/orientcheck.git   # yours: where you get orientcheck from
  ORIENTCHECK_REF: main                                           # yours: a tag or commit, for reproducible gates
  ORIENTCHECK_PREFIX: /opt/orientcheck

jobs:
  gate:
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - name: Install the build dependencies (Debian packages)
        run: |
          apt-get update
          apt-get install -y --no-install-recommends git ca-certificates g++ cmake ninja-build \
            libgtest-dev libgmock-dev librapidcheck-dev libboost-dev libmpfr-dev libmpfi-dev libgmp-dev \
            libcli11-dev nlohmann-json3-dev libfmt-dev libbenchmark-dev libtoml11-dev

      - uses: actions/checkout@v4

      # Building orientcheck's catalogues for its own core takes several minutes: cache the
      # installation, keyed by the orientcheck commit.
      - name: Resolve the orientcheck commit
        id: orientcheck
        run: echo "commit=$(git ls-remote "$ORIENTCHECK_GIT_URL" "$ORIENTCHECK_REF" | cut -f1 | head -n1)" >> "$GITHUB_OUTPUT"
      - name: Cache the orientcheck installation
        id: cache
        uses: actions/cache@v4
        with:
          path: ${{ env.ORIENTCHECK_PREFIX }}
          key: orientcheck-bookworm-${{ steps.orientcheck.outputs.commit }}
      - name: Build and install orientcheck
        if: steps.cache.outputs.cache-hit != 'true'
        run: |
          git clone "$ORIENTCHECK_GIT_URL" /tmp/orientcheck
          git -C /tmp/orientcheck checkout "${{ steps.orientcheck.outputs.commit }}"
          # No third-party backends (ORIENTCHECK_BACKENDS empty): your gate brings its own adapter.
          cmake -S /tmp/orientcheck -B /tmp/orientcheck-build -G Ninja -DCMAKE_BUILD_TYPE=Release \
            -DORIENTCHECK_BACKENDS= -DORIENTCHECK_BUILD_CORE_TESTS=OFF
          # Only what is installed (the tests are not): the gate library, the command line.
          cmake --build /tmp/orientcheck-build --target orientcheck_gate orientcheck orientcheck-bench orientcheck-fit
          cmake --install /tmp/orientcheck-build --prefix "$ORIENTCHECK_PREFIX"

      - name: Configure and build your gate
        run: |
          cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
            -Dorientcheck_DIR="$ORIENTCHECK_PREFIX/lib/cmake/orientcheck"
          cmake --build build --target mylib_gate                 # yours: the NAME you gave orientcheck_add_conformance

      - name: Run the gate
        run: build/mylib_gate --budgets orientcheck/budgets.toml --junit orientcheck-gate.junit.xml   # yours: the budgets file

      - name: Upload the gate's JUnit XML
        if: always()              # also (above all) when the gate failed
        uses: actions/upload-artifact@v4
        with:
          name: orientcheck-gate-junit
          path: orientcheck-gate.junit.xml
      # To see the failed properties and budgets as annotations in the pull request, feed the same
      # file to a JUnit report action of your choice (one testcase per property and per budget).
