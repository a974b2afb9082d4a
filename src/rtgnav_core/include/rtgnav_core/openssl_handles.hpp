// Owning handles for the OpenSSL objects rtgnav's security code uses, and OpenSSL's error
// queue as text. Shared by the participant's checks (rtgnav_core) and the keystore tools.
#pragma once

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <memory>
#include <string>

namespace rtgnav::openssl {

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
inline void free_bio(BIO* bio) { BIO_free_all(bio); }

using Bio = std::unique_ptr<BIO, Deleter<BIO, free_bio>>;
using Certificate = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using KeyContext = std::unique_ptr<EVP_PKEY_CTX, Deleter<EVP_PKEY_CTX, EVP_PKEY_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;

// Empties OpenSSL's error queue into one line ("" if it held nothing).
inline std::string take_errors() {
  std::string text;
  for (unsigned long code; (code = ERR_get_error()) != 0;) {
    char buffer[256];
    ERR_error_string_n(code, buffer, sizeof(buffer));
    text += (text.empty() ? "" : "; ") + std::string(buffer);
  }
  return text;
}

// PEM files; each throws rtgnav::SecurityError naming the file when it is not one.
Certificate read_certificate(const std::string& path);
Key read_private_key(const std::string& path);
Bio open_file(const std::string& path);  // for reading

}  // namespace rtgnav::openssl
