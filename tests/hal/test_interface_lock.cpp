// The interface lock: one ExoRehab master per CAN interface on this machine. flock(2)
// locks belong to open file descriptions, so two locks in one process conflict as two
// processes' do; a forked child shows the other-process case and a killed holder's lock
// is taken over. Each test locks in its own temporary folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hal/can/interface_lock.h"

namespace exo::hal {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The refusal's text, or "" when the lock was taken.
std::string refusal(const std::string& iface, const std::string& folder) {
    try {
        InterfaceLock lock(iface, folder);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

class InterfaceLockTest : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/exorehab-lock-test.XXXXXX";
        ASSERT_NE(mkdtemp(name), nullptr);
        folder = name;
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    std::string folder;
};

// verifies: RC-22
TEST_F(InterfaceLockTest, ASecondLockOnTheSameInterfaceIsRefusedNamingTheHolder) {
    const InterfaceLock first("can0", folder);
    const std::string why = refusal("can0", folder);
    EXPECT_NE(why.find("can0 is driven by another ExoRehab process (pid " +
                       std::to_string(getpid()) + ", since "),
              std::string::npos)
        << why;
    EXPECT_NE(why.find(folder + "/exorehab-can-can0.lock"), std::string::npos) << why;
}

// verifies: RC-22
TEST_F(InterfaceLockTest, OtherInterfacesAreNotLockedAndAReleasedLockIsFree) {
    {
        const InterfaceLock can0("can0", folder);
        EXPECT_EQ(refusal("can1", folder), "");
    }
    EXPECT_EQ(refusal("can0", folder), "") << "the lock outlived its object";
}

// verifies: RC-22
TEST_F(InterfaceLockTest, TheHolderWritesItsPidAndStartTime) {
    const std::time_t before = std::time(nullptr);
    const InterfaceLock lock("vcan0", folder);
    const LockHolder h = parseLockHolder(readFile(lock.path()));
    EXPECT_EQ(h.pid, getpid());
    EXPECT_GE(h.since, before);
    EXPECT_LE(h.since, std::time(nullptr));
}

// verifies: RC-22
TEST_F(InterfaceLockTest, AHolderThatHasNotSignedYetIsStillAHolder) {
    const std::string path = interfaceLockPath(folder, "can0");
    const int fd = open(path.c_str(), O_RDWR | O_CREAT, 0644);  // locked, nothing written
    ASSERT_GE(fd, 0);
    ASSERT_EQ(flock(fd, LOCK_EX), 0);
    const std::string why = refusal("can0", folder);
    EXPECT_NE(why.find("can0 is driven by another ExoRehab process (pid not yet written"),
              std::string::npos)
        << why;
    close(fd);
}

// A child process holds the lock: the parent is refused with the child's pid; once the
// child is killed (SIGKILL: no clean-up of its own) the lock is free again.
// verifies: RC-22
TEST_F(InterfaceLockTest, AnotherProcessesLockRefusesUntilItIsKilled) {
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            const InterfaceLock lock("can0", folder);
            const char ok = 'y';
            if (write(ready[1], &ok, 1) != 1) _exit(2);
            for (;;) pause();
        } catch (...) {
            _exit(1);
        }
    }
    close(ready[1]);
    struct Reaper {  // a failed assertion must not leave the child paused forever
        pid_t pid;
        ~Reaper() {
            if (pid > 0 && kill(pid, SIGKILL) == 0) waitpid(pid, nullptr, 0);
        }
    } reaper{child};
    char ok = 0;
    ASSERT_EQ(read(ready[0], &ok, 1), 1) << "the child could not take the lock";
    close(ready[0]);

    const std::string why = refusal("can0", folder);
    EXPECT_NE(why.find("(pid " + std::to_string(child) + ", since "), std::string::npos) << why;

    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    reaper.pid = 0;
    ASSERT_TRUE(WIFSIGNALED(status));
    const InterfaceLock taken_over("can0", folder);  // throws if the dead holder kept it
    EXPECT_EQ(parseLockHolder(readFile(taken_over.path())).pid, getpid());
}

TEST(InterfaceLockPath, NamesTheInterfaceAndKeepsItInTheFolder) {
    EXPECT_EQ(interfaceLockPath("/run/user/1000", "can0"), "/run/user/1000/exorehab-can-can0.lock");
    EXPECT_EQ(interfaceLockPath("/tmp", "../x y"), "/tmp/exorehab-can-.._x_y.lock");
}

TEST(InterfaceLockPath, TheRuntimeFolderIsXdgRuntimeDirWhenWritableElseTmp) {
    const char* saved = std::getenv("XDG_RUNTIME_DIR");
    const std::string original = saved != nullptr ? saved : "";
    char name[] = "/tmp/exorehab-xdg-test.XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    setenv("XDG_RUNTIME_DIR", name, 1);
    EXPECT_EQ(lockRuntimeFolder(), name);
    setenv("XDG_RUNTIME_DIR", "/nonexistent/exorehab", 1);
    EXPECT_EQ(lockRuntimeFolder(), "/tmp");
    unsetenv("XDG_RUNTIME_DIR");
    EXPECT_EQ(lockRuntimeFolder(), "/tmp");
    if (saved != nullptr) setenv("XDG_RUNTIME_DIR", original.c_str(), 1);
    rmdir(name);
}

TEST(InterfaceLockPath, AnUnreadableHolderTextNamesNobody) {
    EXPECT_EQ(parseLockHolder("").pid, 0);
    EXPECT_EQ(parseLockHolder("garbage").pid, 0);
    EXPECT_EQ(parseLockHolder("4242 1797500000\n").pid, 4242);
    EXPECT_EQ(parseLockHolder("4242 1797500000\n").since, 1797500000);
}

}  // namespace
}  // namespace exo::hal
