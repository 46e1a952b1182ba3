// fuzzball-bench-server: starts a server in synch mode with 22 trivial clients (each answers
// (done) at once) plus a trainer that only kicks off, runs N cycles and prints cycles per
// second and the server's CPU seconds. With --compare PATH the same load runs against another
// rcssserver-compatible binary and the ratio is printed. Figures only, nothing asserted.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Client {
    int fd = -1;
    sockaddr_in dest{};
};

bool portFree(int port) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(fd);
    return ok;
}

int pickPorts() {
    for (int base = 18000; base < 30000; base += 10)
        if (portFree(base) && portFree(base + 1) && portFree(base + 2)) return base;
    return -1;
}

Client makeClient(int port) {
    Client c;
    c.fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(c.fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    int size = 1 << 20;
    setsockopt(c.fd, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
    c.dest.sin_family = AF_INET;
    c.dest.sin_port = htons(static_cast<uint16_t>(port));
    c.dest.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return c;
}

void sendMsg(const Client& c, const std::string& s) {
    sendto(c.fd, s.c_str(), s.size() + 1, 0, reinterpret_cast<const sockaddr*>(&c.dest), sizeof c.dest);
}

// Receives one datagram (non-blocking); updates the destination after the init reply.
bool recvMsg(Client& c, std::string& out) {
    char buf[65536];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = recvfrom(c.fd, buf, sizeof buf - 1, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) return false;
    buf[n] = 0;
    out.assign(buf);
    if (out.rfind("(init", 0) == 0) c.dest = from;
    return true;
}

double cpuSeconds(pid_t pid) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
    std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const size_t rp = s.rfind(')');
    if (rp == std::string::npos) return 0.0;
    std::istringstream in(s.substr(rp + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; i <= 15 && in >> field; ++i) {
        if (i == 14) utime = std::atof(field.c_str());
        if (i == 15) stime = std::atof(field.c_str());
    }
    return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Result {
    bool ok = false;
    int cycles = 0;
    double wall = 0.0, cpu = 0.0;
};

Result runOnce(const std::string& binary, int cycles) {
    Result r;
    const int base = pickPorts();
    if (base < 0) return r;
    const std::string dir = "/tmp/fuzzball-bench-" + std::to_string(getpid());
    std::string mk = "mkdir -p " + dir;
    if (std::system(mk.c_str()) != 0) return r;
    std::vector<std::string> args = {binary,
                                     "server::synch_mode=1",
                                     "server::port=" + std::to_string(base),
                                     "server::coach_port=" + std::to_string(base + 1),
                                     "server::olcoach_port=" + std::to_string(base + 2),
                                     "server::coach=1",
                                     "server::coach_w_referee=1",
                                     "server::game_logging=0",
                                     "server::text_logging=0",
                                     "server::half_time=100000",
                                     "server::connect_wait=100000",
                                     "server::drop_ball_time=1000000"};
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(dir.c_str()) != 0) _exit(127);
        // rcssserver reads/writes ~/.rcssserver/*.conf (expanded from $USER); a stale config
        // from another version makes it exit, so point it at the scratch folder.
        setenv("RCSS_CONF_DIR", dir.c_str(), 1);
        if (!freopen("server.out", "w", stdout) || !freopen("server.out", "a", stderr)) _exit(127);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    // wait for the ports
    for (int i = 0; i < 200 && portFree(base); ++i) usleep(20000);
    usleep(200000);

    std::vector<Client> players;
    std::string msg;
    for (int i = 0; i < 22; ++i) {
        Client c = makeClient(base);
        sendMsg(c, std::string("(init ") + (i < 11 ? "BenchL" : "BenchR") + " (version 19)" +
                       (i % 11 == 0 ? " (goalie)" : "") + ")");
        const auto end = Clock::now() + std::chrono::seconds(5);
        bool got = false;
        while (!got && Clock::now() < end) {
            while (recvMsg(c, msg))
                if (msg.rfind("(init", 0) == 0) got = true;
            if (!got) usleep(1000);
        }
        if (!got) {
            std::cerr << "no init reply from " << binary << "; its output:\n";
            std::string cat = "cat " + dir + "/server.out >&2; rm -rf " + dir;
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
            if (std::system(cat.c_str()) != 0) std::cerr << "(no output)\n";
            return r;
        }
        players.push_back(c);
    }
    Client trainer = makeClient(base + 1);
    sendMsg(trainer, "(init (version 19))");
    {
        const auto end = Clock::now() + std::chrono::seconds(5);
        bool got = false;
        while (!got && Clock::now() < end) {
            while (recvMsg(trainer, msg))
                if (msg.rfind("(init", 0) == 0) got = true;
            if (!got) usleep(1000);
        }
    }
    sendMsg(trainer, "(start)");

    std::vector<pollfd> fds;
    for (auto& c : players) fds.push_back({c.fd, POLLIN, 0});
    fds.push_back({trainer.fd, POLLIN, 0});
    int time = 0, start_time = -1;
    Clock::time_point t0;
    double cpu0 = 0;
    const auto give_up = Clock::now() + std::chrono::seconds(120 + cycles / 20);
    while (Clock::now() < give_up) {
        if (poll(fds.data(), fds.size(), 2000) <= 0) {
            std::cerr << "server stopped answering\n";
            break;
        }
        for (size_t i = 0; i < players.size(); ++i) {
            while (recvMsg(players[i], msg)) {
                if (msg == "(think)") {
                    sendMsg(players[i], "(done)");
                } else if (i == 0 && msg.rfind("(sense_body ", 0) == 0) {
                    time = std::atoi(msg.c_str() + 12);
                    if (start_time < 0 && time >= 1) {
                        start_time = time;
                        t0 = Clock::now();
                        cpu0 = cpuSeconds(pid);
                    }
                }
            }
        }
        while (recvMsg(trainer, msg)) {
        }
        if (start_time >= 0 && time - start_time >= cycles) break;
    }
    if (start_time >= 0) {
        r.wall = std::chrono::duration<double>(Clock::now() - t0).count();
        r.cpu = cpuSeconds(pid) - cpu0;
        r.cycles = time - start_time;
        r.ok = r.cycles >= cycles;
    }
    kill(pid, SIGINT);
    int status = 0;
    for (int i = 0; i < 100 && waitpid(pid, &status, WNOHANG) == 0; ++i) usleep(50000);
    if (waitpid(pid, &status, WNOHANG) == 0) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
    }
    for (auto& c : players) close(c.fd);
    close(trainer.fd);
    std::string rm = "rm -rf " + dir;
    if (std::system(rm.c_str()) != 0) std::cerr << "could not remove " << dir << "\n";
    return r;
}

void print(const std::string& name, const Result& r) {
    std::printf("%-40s cycles %6d  wall %7.2f s  %8.1f cycles/s  server CPU %6.2f s (%.3f ms/cycle)\n",
                name.c_str(), r.cycles, r.wall, r.cycles / r.wall, r.cpu, 1000.0 * r.cpu / r.cycles);
}

}  // namespace

int main(int argc, char** argv) {
    int cycles = 6000;
    std::string compare;
    std::string self = argv[0];
    std::string server = self.substr(0, self.find_last_of('/') + 1) + "fuzzball-server";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--cycles" && i + 1 < argc) cycles = std::atoi(argv[++i]);
        else if (a == "--compare" && i + 1 < argc) compare = argv[++i];
        else if (a == "--server" && i + 1 < argc) server = argv[++i];
        else {
            std::cout << "usage: fuzzball-bench-server [--cycles N] [--compare PATH] [--server PATH]\n";
            return a == "--help" ? 0 : 2;
        }
    }
    signal(SIGPIPE, SIG_IGN);
    // The server runs in its own scratch directory: resolve the paths first.
    for (std::string* p : {&server, &compare}) {
        if (p->empty() || p->find('/') == std::string::npos) continue;
        char buf[PATH_MAX];
        if (realpath(p->c_str(), buf)) *p = buf;
    }
    std::printf("synch mode, 22 clients answering (done) at once, %d cycles\n", cycles);
    const Result ours = runOnce(server, cycles);
    if (!ours.ok) {
        std::cerr << "benchmark of " << server << " failed\n";
        return 1;
    }
    print("fuzzball-server", ours);
    if (!compare.empty()) {
        const Result other = runOnce(compare, cycles);
        if (!other.ok) {
            std::cerr << "benchmark of " << compare << " failed\n";
            return 1;
        }
        print(compare, other);
        std::printf("ratio (other / fuzzball-server): wall %.2fx, server CPU %.2fx\n",
                    other.wall / ours.wall, other.cpu / ours.cpu);
    }
    struct rusage ru{};
    getrusage(RUSAGE_CHILDREN, &ru);
    std::printf("children total CPU (getrusage): %.2f s\n",
                ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec));
    return 0;
}
