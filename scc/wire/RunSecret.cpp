#include "scc/wire/RunSecret.h"

#include <sys/random.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace scc::wire {
namespace {

// Dispatches to the servant only a request that carries the secret. A wrong or missing one
// gets ObjectNotExistException, the answer for an identity that is not there: a caller
// without the secret learns nothing about what is.
class SecretCheck : public Ice::DispatchInterceptor {
 public:
  SecretCheck(std::shared_ptr<Ice::Object> servant, std::string secret)
      : servant_(std::move(servant)), secret_(std::move(secret)) {}

  bool dispatch(Ice::Request& request) override {
    const Ice::Current& current = request.getCurrent();
    auto it = current.ctx.find(kRunSecretContextKey);
    if (it == current.ctx.end() || !sameSecret(it->second)) {
      throw Ice::ObjectNotExistException(__FILE__, __LINE__, current.id, current.facet,
                                         current.operation);
    }
    return servant_->ice_dispatch(request);
  }

 private:
  // In time independent of where the first difference is.
  [[nodiscard]] bool sameSecret(const std::string& given) const {
    if (given.size() != secret_.size()) return false;
    unsigned char diff = 0;
    for (std::size_t i = 0; i < given.size(); ++i)
      diff |= static_cast<unsigned char>(given[i] ^ secret_[i]);
    return diff == 0;
  }

  std::shared_ptr<Ice::Object> servant_;
  std::string secret_;
};

}  // namespace

std::string runSecret() {
  const char* s = std::getenv(kRunSecretVariable);
  return s != nullptr ? std::string(s) : std::string();
}

bool createRunSecret(std::string& error) {
  unsigned char bytes[32];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::string("getrandom: ") + std::strerror(errno);
      return false;
    }
    got += static_cast<std::size_t>(n);
  }
  static const char* const kHex = "0123456789abcdef";
  std::string hex;
  for (unsigned char b : bytes) {
    hex += kHex[b >> 4];
    hex += kHex[b & 15];
  }
  if (setenv(kRunSecretVariable, hex.c_str(), 1) != 0) {
    error = std::string("setenv: ") + std::strerror(errno);
    return false;
  }
  return true;
}

std::shared_ptr<Ice::Object> secretChecked(std::shared_ptr<Ice::Object> servant) {
  std::string secret = runSecret();
  if (secret.empty()) return servant;
  return std::make_shared<SecretCheck>(std::move(servant), std::move(secret));
}

}  // namespace scc::wire
