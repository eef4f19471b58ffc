# SOUP (IEC 62304 5.3.3, 5.3.4, 7.1.2, 7.1.3): every library the project chose, written once
# by hand: its Debian packages, what it is for, why it is trusted, what we rely on it for,
# and the anomalies that matter. The versions this build used, the minimum the .deb
# declares and the link to each one's Debian bug list are generated into
# build/safety/soup.md by scripts/check-soup.sh (ctest's safety.soup), which fails when a
# library the executables link directly, or a package owning a header our files include,
# is in no entry here, or when an entry is used by nothing.
#
# "Chosen" means named by the project itself: linked directly by exorehab or exorehab-cli
# (ELF NEEDED) or included by our own source files. What those pull in (Qt's ICU, HarfBuzz,
# libpng, ...) comes with the chosen package's own Debian dependencies and is not listed.
# `packages` lists every Debian package of the entry the build may use: the runtime library
# and its -dev package. Kinds: library (linked), header-only (compiled in), platform (the C
# and C++ runtime and the kernel's API), test-tool (tests only, never shipped).
#
# Every entry comes from Debian 12 (bookworm): Debian's maintainers package it, its
# security team and stable updates fix it, and its bug list is public (the links in
# soup.md). At every update of the station or the build image, read the lists of the
# packages whose version changed, and note here an anomaly that reaches what we rely on.

soup:
  - name: Qt 6 (Core, Gui, Widgets, Concurrent, Test)
    kind: library
    packages: [libqt6core6, libqt6gui6, libqt6widgets6, qt6-base-dev]
    purpose: >-
      The GUI (pages, dialogs, the event loop, translations), the PDF reports (QPdfWriter,
      QPainter) in both programs, the worker threads of the GUI (QtConcurrent's templates,
      on QtCore's thread pool), and the Qt Test framework of tests/ui (libqt6test6, linked
      by the tests only).
    trusted: >-
      Developed by The Qt Company and its open-source community, used by KDE and by medical
      and industrial products; packaged by Debian's Qt/KDE team.
    relied_on: >-
      The event loop delivers the emergency stop's click and keys (Escape, F12 as window
      shortcuts) to the session's command path; QPdfWriter writes the reports; QTranslator
      the French. Never on the real-time thread.
    anomalies: >-
      Qt 6.4 is not one of Qt's long-term-support releases: its fixes come through Debian's
      stable updates only. A blocked GUI thread stops the window's stop controls (HAZ-8:
      the wired emergency stop, and the window watch of issue 27). The offscreen platform
      of the tests has no window manager: window-size behaviour is checked there only as
      Qt computes it.

  - name: SQLite 3
    kind: library
    packages: [libsqlite3-0, libsqlite3-dev]
    purpose: >-
      The session database (subjects, sessions, the 1 kHz log, weights, accounts, the audit
      trail) and the rescue files.
    trusted: >-
      Public domain, tested to aviation-grade branch coverage by its developers, the most
      deployed database engine; packaged by Debian.
    relied_on: >-
      Atomic transactions that survive a crash with WAL and synchronous=FULL;
      PRAGMA application_id, user_version, integrity_check; foreign keys; triggers (the
      audit chain); SQLITE_FCNTL_HAS_MOVED (a removed or replaced file); SQLITE_FULL.
    anomalies: >-
      WAL needs every connection on the same host: a database on a network file system
      corrupts (SQLite's own documentation); the file stays on the station's disk (a shared
      server is issue 28's PostgreSQL). A process that rewrites the whole file can forge
      the audit chain: the chain detects edits, it does not prevent them.

  - name: libpq (PostgreSQL's C client library)
    kind: library
    packages: [libpq5, libpq-dev]
    purpose: >-
      The server engine of db/ (db/pg_engine.cpp): the same repositories on a PostgreSQL
      server when --db is a postgresql:// URI (issue 28). SQLite stays the default.
    trusted: >-
      Maintained by the PostgreSQL Global Development Group with the server, the reference
      client every PostgreSQL driver builds on or mirrors; packaged by Debian's PostgreSQL
      team.
    relied_on: >-
      PQconnectdbParams with our keepalive and tcp_user_timeout defaults under the URI's own;
      PQconninfoParse to refuse a malformed URI or one with a password (credentials from
      ~/.pgpass or PGSERVICEFILE); PQexecParams with typed parameters (bytea in binary);
      PQtransactionStatus; SQLSTATE in PQresultErrorField.
    anomalies: >-
      A statement's SQL errors surface when it first runs, not when it is prepared. A dead
      server is seen within about 30 s (tcp_user_timeout), not at once. Not on the real-time
      thread.

  - name: spdlog
    kind: library
    packages: [libspdlog1.10, libspdlog-dev]
    purpose: The console and rotating file log of both programs.
    trusted: Widely used C++ logging library, MIT licence, packaged by Debian.
    relied_on: Log lines of faults and refusals reach the console and the log file.
    anomalies: >-
      It allocates and takes locks: it is never called from the real-time thread (a design
      rule checked by the no-allocation tests). Debian builds it against the packaged fmt
      (libfmt9), so both must move together.

  - name: fmt
    kind: library
    packages: [libfmt9, libfmt-dev]
    purpose: Text formatting, and the CSV's doubles in their shortest form that reads back exactly.
    trusted: The formatting library behind C++20's std::format, MIT licence, packaged by Debian.
    relied_on: >-
      A double written by "{}" reads back to the same bits (replay reproduces a simulation
      digit for digit: cli.replay_reproduces_simulate).
    anomalies: >-
      Not used on the real-time thread (it may allocate). Its ABI changes with its major
      version (libfmt9).

  - name: yaml-cpp
    kind: library
    packages: [libyaml-cpp0.7, libyaml-cpp-dev]
    purpose: >-
      Reading the configuration, exercise, subject and drive files, and this risk file's
      checker.
    trusted: The common C++ YAML parser, MIT licence, packaged by Debian.
    relied_on: >-
      The parse tree with each node's line and column (our errors name the file, the line and
      the key).
    anomalies: >-
      It hands scalars over as text: every key, type and range is checked by our own code
      (core/config/yaml_fields and the loaders, RC-39), not by the library.

  - name: libsodium
    kind: library
    packages: [libsodium23, libsodium-dev]
    purpose: Argon2id password hashes and SHA-256 of the audit chain.
    trusted: >-
      A maintained, audited fork of NaCl with constant-time comparisons, ISC licence,
      packaged by Debian; no cryptography is written by hand here.
    relied_on: >-
      crypto_pwhash_str_alg / crypto_pwhash_str_verify (Argon2id), crypto_hash_sha256,
      randombytes.
    anomalies: >-
      sodium_init must run before any use; the login cost (t = 2, m = 32 MiB) is our choice,
      kept in the hash string.

  - name: Zstandard
    kind: library
    packages: [libzstd1, libzstd-dev]
    purpose: Compressing the 1 kHz log's chunks (layout 3).
    trusted: Developed by Meta, used by the Linux kernel and Debian's own packages, BSD licence.
    relied_on: Lossless round trip; the frame's content checksum (a damaged chunk is refused).
    anomalies: >-
      The decompressed size comes from our own header and is compared, so a frame cannot make
      the decoder write past its buffer.

  - name: zlib
    kind: library
    packages: [zlib1g, zlib1g-dev]
    purpose: CRC-32 of the learned-weights blobs; reading the log's older chunk layouts 1 and 2.
    trusted: The reference deflate library, used almost everywhere, packaged by Debian.
    relied_on: crc32 and inflate.
    anomalies: Layouts 1 and 2 are only read; new chunks use zstd.

  - name: Eigen 3
    kind: header-only
    packages: [libeigen3-dev]
    purpose: Fixed-size linear algebra of the models and controllers.
    trusted: The standard C++ linear algebra library, MPL 2 licence, packaged by Debian.
    relied_on: >-
      Fixed-size matrices (Eigen::Matrix<double, N, 1>) that never allocate, on the real-time
      path.
    anomalies: >-
      Dynamic-size types allocate: they are kept off the real-time path (the no-allocation
      tests). Over-aligned fixed-size members need C++17's aligned new, which C++20 gives.

  - name: Boost.Lockfree (Boost 1.74 headers)
    kind: header-only
    packages: [libboost1.74-dev]
    purpose: >-
      The wait-free single-producer single-consumer rings between the real-time thread and its
      consumers.
    trusted: Peer-reviewed Boost library, Boost licence, packaged by Debian.
    relied_on: spsc_queue push and pop without locks or allocation once constructed.
    anomalies: >-
      Correct only with one producer and one consumer thread: each ring has exactly one of each (core/runtime/spsc_ring.h).

  - name: CLI11
    kind: header-only
    packages: [libcli11-dev]
    purpose: exorehab-cli's command line (and this checker's).
    trusted: Widely used header-only parser, BSD licence, packaged by Debian.
    relied_on: Options parsed as declared, unknown options refused.
    anomalies: >-
      None that reach a session: every value is checked again by our own code.

  - name: nlohmann-json
    kind: header-only
    packages: [nlohmann-json3-dev]
    purpose: JSON summaries, exports, the audit rows' changes.
    trusted: The common C++ JSON library, MIT licence, packaged by Debian.
    relied_on: Parsing and writing JSON, exceptions on malformed input.
    anomalies: >-
      NaN and infinity are written as null (its documented behaviour): a non-finite figure in a summary reads as missing.

  - name: GNU C library
    kind: platform
    packages: [libc6, libc6-dev]
    purpose: >-
      The C runtime, POSIX threads, clock_nanosleep, SCHED_FIFO and mlockall, sockets
      (SocketCAN), flock.
    trusted: Debian 12's own C library.
    relied_on: >-
      CLOCK_MONOTONIC absolute-deadline sleeps; flock released by the kernel with its holder;
      sockets.
    anomalies: >-
      Real-time scheduling and the memory lock need privileges a stock station does not grant
      (issue 27).

  - name: GNU C++ library and GCC runtime
    kind: platform
    packages: [libstdc++6, libstdc++-12-dev, libgcc-s1]
    purpose: The C++20 standard library and the unwinder.
    trusted: GCC 12, Debian 12's compiler.
    relied_on: Containers, atomics, threads, chrono, filesystem; std::pow and the math functions.
    anomalies: >-
      std::pow of a negative base with a fractional exponent gives NaN, as the standard says: the controllers' odd powers are our own (core/control).

  - name: Linux kernel API (SocketCAN)
    kind: platform
    packages: [linux-libc-dev]
    purpose: >-
      The kernel's user-space headers for SocketCAN (linux/can.h, linux/can/error.h) and the
      sockets the CAN backend opens.
    trusted: Debian 12's kernel headers; SocketCAN is the kernel's own CAN stack.
    relied_on: Raw CAN sockets with kernel filters, receive timestamps, error frames (bus-off).
    anomalies: >-
      The build machines' kernel has no CAN support: the real stack is tested in a QEMU
      guest with Debian's kernel (vm.socketcan_on_real_kernel), skipped where QEMU is missing.

  - name: GoogleTest
    kind: test-tool
    packages: [libgtest-dev]
    purpose: The unit and integration tests of core, hal, db, services, tools and the VM guest.
    trusted: Google's C++ test framework, packaged by Debian.
    relied_on: A failed expectation fails the test; GTEST_SKIP marks a skip that CTest reports.
    anomalies: Not shipped.

  - name: Google Benchmark
    kind: test-tool
    packages: [libbenchmark-dev]
    purpose: The benchmarks behind the figures of the notes (tests/bench).
    trusted: Google's C++ benchmark library, packaged by Debian.
    relied_on: Timings only; no test's verdict depends on it.
    anomalies: Not shipped.
