#!/usr/bin/env bash
# Installs deck into a fresh prefix and builds a small consumer project against it with
# find_package(deck) + target_link_libraries(app deck::detector).
#   install_consumer.sh BUILD_DIR CONSUMER_SRC WORK_DIR
set -eu
build="$1" src="$2" work="$3"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
