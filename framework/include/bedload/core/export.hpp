// Symbol visibility for the bedload framework library. Everything is compiled
// with hidden visibility; classes and functions shared with plugins are marked
// BEDLOAD_API so that their type information is unique across libraries.
#pragma once

#define BEDLOAD_API __attribute__((visibility("default")))
