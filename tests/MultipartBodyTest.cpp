// phongd reads a multipart/form-data body whole (MultipartBody.h) where
// httplib read it as it arrived: the same random bodies, valid and spoiled,
// are sent to a plain httplib server, whose handler keeps the form httplib's
// own reader made, and read by readMultipartBody. Both must take the same
// bodies, into the same fields and files, and refuse the same others.
#include "MultipartBody.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace phongd {
namespace {

// Bytes as a trace can show them, and the test report's XML can hold them.
std::string printable(std::string_view bytes) {
    std::string out;
    for (const char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\r') out += "\\r";
        else if (c == '\n') out += "\\n";
        else if (u < 0x20 || u >= 0x7f || c == '\\') out += "\\x" + std::string(1, "0123456789abcdef"[u >> 4]) + "0123456789abcdef"[u & 15];
        else out += c;
    }
    return out;
}

// What a form holds, in a form that compares: every field and file as
// (name, file name, content type, bytes), in name order, the bytes printable.
using Entry = std::tuple<std::string, std::string, std::string, std::string>;

std::vector<Entry> entriesOf(const httplib::MultipartFormData& form) {
    std::vector<Entry> entries;
    for (const auto& [name, field] : form.fields) entries.emplace_back(name, "", "", printable(field.content));
    for (const auto& [name, file] : form.files) {
        entries.emplace_back(name, printable(file.filename), file.content_type, printable(file.content));
    }
    return entries;
}

class HttplibsReader {
public:
    HttplibsReader() {
        m_server.Post("/form", [this](const httplib::Request& req, httplib::Response& res) {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_form = req.form;
            res.set_content("read", "text/plain");
        });
        m_port = m_server.bind_to_any_port("127.0.0.1");
        m_thread = std::thread([this] { m_server.listen_after_bind(); });
        m_server.wait_until_ready();
    }
    ~HttplibsReader() {
        m_server.stop();
        m_thread.join();
    }

    // httplib's form of the body, or nullopt where it refused it.
    std::optional<std::vector<Entry>> read(const std::string& body, const std::string& boundary) {
        httplib::Client client("127.0.0.1", m_port);
        const httplib::Result result = client.Post("/form", body, "multipart/form-data; boundary=" + boundary);
        if (!result || result->status != 200) return std::nullopt;
        std::lock_guard<std::mutex> lock(m_mutex);
        return entriesOf(m_form);
    }

private:
    httplib::Server m_server;
    int m_port = 0;
    std::thread m_thread;
    std::mutex m_mutex;
    httplib::MultipartFormData m_form;
};

std::optional<std::vector<Entry>> readHere(std::string body, const std::string& boundary) {
    httplib::MultipartFormData form;
    if (readMultipartBody(body, boundary, form)) return std::nullopt;
    return entriesOf(form);
}

// A random body: a preamble or none, one to five parts (names, file names and
// types of the kinds a browser or curl sends, other headers, bytes that hold
// line ends, dashes and most of the boundary), an epilogue or none; and, one
// time in two, one fault put in.
std::string randomBody(std::mt19937& random, const std::string& boundary) {
    auto pick = [&](int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(random)); };
    auto word = [&](const std::string& alphabet, int length) {
        std::string out;
        for (int i = 0; i < length; ++i) out += alphabet[std::size_t(pick(int(alphabet.size())))];
        return out;
    };
    const std::string nameChars = "abcXYZ019._- ";
    std::string body = pick(4) == 0 ? "a preamble\r\n" : "";
    const int parts = 1 + pick(5);
    for (int p = 0; p < parts; ++p) {
        body += "--" + boundary + "\r\n";
        std::string disposition = "Content-Disposition: form-data; name=\"" + word(nameChars, 1 + pick(8)) + "\"";
        if (pick(2)) disposition += "; filename=\"" + word(nameChars, pick(3) ? 1 + pick(8) : 0) + "\"";
        if (pick(8) == 0) disposition += "; filename*=UTF-8''" + word("abc%20", 1 + pick(6));
        std::vector<std::string> headers = {disposition};
        if (pick(2)) headers.push_back((pick(2) ? "Content-Type: " : "content-type:") + std::string("model/gltf-binary"));
        if (pick(3) == 0) headers.push_back("X-Note: " + word("ab c", 1 + pick(5)));
        std::shuffle(headers.begin(), headers.end(), random);
        for (const std::string& header : headers) body += header + "\r\n";
        body += "\r\n";
        const int pieces = pick(6);
        for (int k = 0; k < pieces; ++k) {
            switch (pick(pick(10) ? 5 : 6)) {  // a whole boundary inside a part, followed by a byte, now and then
                case 5: body += "\r\n--" + boundary + "ZZContent-Disposition: form-data; name=\"q\"\r\n\r\n"; break;
                case 0: body += "\r\n"; break;
                case 1: body += "--"; break;
                case 2: body += "\r\n--" + boundary.substr(0, boundary.size() - 1); break;
                case 3: body += std::string(1, char(pick(256))); break;
                default: body += word("xyz\r\n-", 1 + pick(40)); break;
            }
        }
        body += "\r\n";
    }
    body += "--" + boundary + "--";
    if (pick(3) == 0) body += "\r\nan epilogue";
    if (pick(2)) {
        switch (pick(6)) {
            case 0: body.resize(std::size_t(pick(int(body.size())))); break;                       // cut short
            case 1: body.replace(body.rfind("--"), 2, "xx"); break;                               // no last boundary
            case 2: body.insert(body.find("\r\n\r\n"), "\r\nno colon here"); break;               // a bad header
            case 3: body.replace(body.find("name="), 5, "nome="); break;                          // no name
            case 4: body.insert(body.find("\r\n", body.find(boundary)), "  "); break;             // a boundary line padded
            default: body.insert(body.find("\r\n") + 2, "Content-Disposition: form-data; x=1\r\n"); break;
        }
    }
    return body;
}

TEST(MultipartBody, RandomBodiesReadAsHttplibReadsThem) {
    HttplibsReader httplib;
    std::mt19937 random(20261221);
    int taken = 0, refused = 0;
    for (int c = 0; c < 400; ++c) {
        const std::string boundary = "----phongd" + std::to_string(random() % 100000);
        const std::string body = randomBody(random, boundary);
        SCOPED_TRACE("case " + std::to_string(c) + ": " + printable(body.substr(0, 400)));
        const auto theirs = httplib.read(body, boundary);
        const auto ours = readHere(body, boundary);
        ASSERT_EQ(ours.has_value(), theirs.has_value());
        if (theirs) {
            EXPECT_EQ(*ours, *theirs);
            ++taken;
        } else {
            ++refused;
        }
    }
    // Both kinds met often enough for the comparison to mean something.
    std::printf("%d bodies taken, %d refused\n", taken, refused);
    EXPECT_GT(taken, 100);
    EXPECT_GT(refused, 100);
}

TEST(MultipartBody, TheLargestPartKeepsTheBodysBytes) {
    const std::string file(1 << 20, 'g');
    std::string body = "--b\r\nContent-Disposition: form-data; name=\"scene\"\r\n\r\n{}\r\n"
                       "--b\r\nContent-Disposition: form-data; name=\"a.glb\"; filename=\"a.glb\"\r\n\r\n" +
                       file + "\r\n--b--\r\n";
    const char* bytes = body.data();
    httplib::MultipartFormData form;
    ASSERT_FALSE(readMultipartBody(body, "b", form));
    ASSERT_EQ(form.files.count("a.glb"), 1u);
    EXPECT_EQ(form.files.find("a.glb")->second.content, file);
    EXPECT_EQ(form.files.find("a.glb")->second.content.data(), bytes) << "moved, not copied";
    EXPECT_EQ(form.fields.find("scene")->second.content, "{}");
}

}  // namespace
}  // namespace phongd
