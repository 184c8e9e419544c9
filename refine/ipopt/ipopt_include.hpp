#pragma once
// The one way sprout includes Ipopt. Debian's Ipopt 3.11 headers need HAVE_CSTDDEF (its
// pkg-config flags define it; a build that skips them would fail in IpTypes.hpp without it).
#ifndef HAVE_CSTDDEF
#define HAVE_CSTDDEF
#endif
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
