// libFuzzer target over what an offerer does with the bytes of an Ice request before its
// visits see them: the in-parameters of RemoteStateOfferer::enter / sendEvent / breakVisit /
// echo and of VisitCallback::finished (the reply the caller reads), unmarshalled from the
// request's encapsulation exactly as the generated dispatch code does (Ice::InputStream,
// readAll), then the parameters decoded as the servant decodes them (wire::decodeParams: type
// names that do not parse, JSON that does not fit the type, huge values). The first byte picks
// the operation, the rest is the encapsulation's body (its header is added here, so that
// mutations reach the fields rather than the size check).
//
// Checked: Ice refuses a malformed request with an Ice::Exception and nothing else goes wrong;
// a parameter is either decoded with the type it names or dropped with a reason; what was
// decoded, sent back as a reply (encodeParams, marshalled, unmarshalled, decoded), is the same
// values; a small reply is never said to be over Ice.MessageSizeMax.
//
// Found: Ice 3.7.8's InputStream::readAndCheckSeqSize checks a sequence's element count against
// the bytes left as `position + count * minWireSize` in an int, which overflows: a Params count
// of about 2^31 / 3 or more passes the check and the reader allocates count * sizeof(Param)
// (68 GB or more). The same overflow is reached in the sequences of a proxy (the callback of
// enter), read inside libIce.
// See crashes/ice_params/. readParams() refuses such a count before Ice sees it, so that the
// fuzzer goes on to what lies behind it.
//
// The servant's bookkeeping of visits (OffererServant with a VisitRunner, per connection) is
// fuzz_offerer's.
#include <Ice/Ice.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "FuzzChecks.h"
#include "scc/json/ValueCodec.h"
#include "scc/wire/IceValues.h"
#include "scc/wire/RemoteStateOfferer.h"

namespace {

using scc::fuzz::violated;
using scc::wire::Params;

const std::shared_ptr<Ice::Communicator>& communicator() {
  // No endpoints, no threads of its own: only what reading a proxy needs. Destroyed at exit
  // (Ice warns about a communicator that was not).
  struct Owner {
    std::shared_ptr<Ice::Communicator> communicator;
    ~Owner() { communicator->destroy(); }
  };
  static const Owner owner{[] {
    Ice::InitializationData init;
    init.properties = Ice::createProperties();
    init.properties->setProperty("Ice.Warn.Connections", "0");
    return Ice::initialize(init);
  }()};
  return owner.communicator;
}

std::vector<Ice::Byte> encapsulation(const std::uint8_t* body, std::size_t size) {
  std::vector<Ice::Byte> out;
  Ice::OutputStream os(communicator(), Ice::currentEncoding);
  os.startEncapsulation();
  os.writeBlob(reinterpret_cast<const Ice::Byte*>(body), size);
  os.endEncapsulation();
  os.finished(out);
  return out;
}

// Reads a Params as the generated code does, unless its count is one that overflows Ice's
// check (above): false then. SCC_FUZZ_ICE_UNGUARDED=1 lets Ice read it (to see the bug).
bool unguardedIce() {
  static const bool unguarded = std::getenv("SCC_FUZZ_ICE_UNGUARDED") != nullptr;
  return unguarded;
}

bool readParams(Ice::InputStream& is, Params& params) {
  if (unguardedIce()) {
    is.read(params);
    return true;
  }
  // Ice adds the count times the minimal size to the position, in an int.
  auto at = is.i;
  const long long position = is.i - is.b.begin();
  const long long count = is.readSize();
  is.i = at;
  if (position + count * Ice::StreamableTraits<scc::wire::Param>::minWireSize >
      std::numeric_limits<Ice::Int>::max()) {
    return false;
  }
  is.read(params);
  return true;
}

// The servant's decoding, and the reply path back over the wire.
void checkParams(const Params& params) {
  std::string error;
  scc::runtime::RemoteStates::Parameters values = scc::wire::decodeParams(params, error);
  if (values.size() > params.size()) violated("decodeParams returned more values than it got");
  if ((values.size() < params.size()) != !error.empty())
    violated("decodeParams dropped a parameter without saying why, or said why for none", error);
  // Decoded in order, each with the type it names; the others dropped.
  std::size_t bytes = 0;
  std::size_t j = 0;
  for (const scc::wire::Param& p : params) {
    bytes += p.name.size() + p.type.size() + p.json.size();
    scc::model::Type type = scc::model::Type::parse(p.type);
    if (!type.valid() || !scc::json::parseAnyValue(p.json, type)) continue;
    if (j >= values.size() || values[j].first != p.name || values[j].second.type() != type)
      violated("a parameter that decodes is not among the values, or has another type", p.type);
    ++j;
  }
  if (j != values.size()) violated("decodeParams returned values that do not decode");

  Params encoded = scc::wire::encodeParams(values);
  if (bytes < 512 * 1024 && scc::wire::overMessageLimit(encoded, *communicator(), "the reply"))
    violated("a small reply is said to be over Ice.MessageSizeMax");
  Ice::OutputStream os(communicator(), Ice::currentEncoding);
  os.startEncapsulation();
  os.writeAll(encoded);
  os.endEncapsulation();
  std::vector<Ice::Byte> wire;
  os.finished(wire);
  Ice::InputStream is(communicator(), Ice::currentEncoding, wire);
  Params back;
  is.startEncapsulation();
  is.readAll(back);
  is.endEncapsulation();
  std::string againError;
  auto again = scc::wire::decodeParams(back, againError);
  if (!againError.empty())
    violated("a reply as sent does not decode", againError + "\n" + params.front().json);
  if (again.size() != values.size()) violated("a reply as sent has other parameters");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (again[i].first != values[i].first || !(again[i].second == values[i].second))
      violated("a reply as sent decodes to other values", encoded[i].json);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  if (size == 0) return 0;
  std::vector<Ice::Byte> encaps = encapsulation(bytes + 1, size - 1);
  Ice::InputStream is(communicator(), Ice::currentEncoding, encaps);
  Params params;
  try {
    is.startEncapsulation();
    long long visit = 0;
    std::string text;
    switch (bytes[0] % 5) {
      case 0: {  // enter(visit, state, inputs, callback)
        std::shared_ptr<scc::wire::VisitCallbackPrx> callback;
        is.readAll(visit, text);
        if (!readParams(is, params)) return 0;
        // The callback proxy's own sequences (facet path, endpoints) meet the same Ice bug
        // inside libIce, where no guard can go: read only under SCC_FUZZ_ICE_UNGUARDED.
        if (unguardedIce()) is.read(callback);
        break;
      }
      case 1:  // sendEvent(visit, event, params)
        is.readAll(visit, text);
        if (!readParams(is, params)) return 0;
        break;
      case 2:  // breakVisit(visit)
        is.readAll(visit);
        break;
      case 3: {  // echo(payload, replyBytes)
        Ice::ByteSeq payload;
        int replyBytes = 0;
        is.readAll(payload, replyBytes);
        break;
      }
      default: {  // VisitCallback::finished(visit, event, outputs, reason)
        std::string reason;
        is.readAll(visit, text);
        if (!readParams(is, params)) return 0;
        is.read(reason);
        break;
      }
    }
    if (bytes[0] % 5 != 0 || unguardedIce()) is.endEncapsulation();
  } catch (const Ice::Exception&) {
    return 0;  // the dispatch answers with an exception; the servant never sees the request
  }
  checkParams(params);
  return 0;
}
