// Accounts: passwords (policy, Argon2id), logins with the lock-out and its end (an injected
// clock), roles and the refusal that names the role needed, and the trail of each.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/database.h"
#include "services/accounts/account_service.h"
#include "services/accounts/password_policy.h"
#include "services/records/subject_records.h"

namespace exo::accounts {
namespace {

using std::chrono::system_clock;

class AccountsTest : public ::testing::Test {
  protected:
    AccountsTest()
        : dir_(std::filesystem::temp_directory_path() /
               ("exorehab-accounts-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name())),
          database_((std::filesystem::create_directories(dir_), dir_ / "a.sqlite").string()),
          service_(
              database_.connection(), [this] { return now_; }, kTestCost) {}
    ~AccountsTest() override { std::filesystem::remove_all(dir_); }

    std::size_t rowsWith(const char* action) {
        std::size_t n = 0;
        for (const auto& r : db::audit::list(database_.connection())) n += r.action == action;
        return n;
    }

    std::filesystem::path dir_;
    db::Database database_;
    system_clock::time_point now_ = system_clock::from_time_t(1'800'000'000);
    AccountService service_;
};

TEST(PasswordPolicy, NeedsTenCharactersAndNotTheUserName) {
    EXPECT_EQ(passwordProblems("anna", "short").size(), 1u);
    EXPECT_NE(passwordProblems("anna", "short")[0].find("at least 10"), std::string::npos);
    EXPECT_EQ(passwordProblems("annabelle01", "AnnaBelle01").size(), 1u);
    EXPECT_TRUE(passwordProblems("anna", "a long passphrase").empty());
    EXPECT_THROW(checkPassword("anna", "anna"), std::invalid_argument);
}

TEST(PasswordHash, Argon2idWithItsSaltAndCostVerifiesOnlyThePassword) {
    const std::string h = hashPassword("a long passphrase", kTestCost);
    EXPECT_EQ(h.rfind("$argon2id$v=19$m=8,t=1,p=1$", 0), 0u) << h;
    EXPECT_NE(hashPassword("a long passphrase", kTestCost), h);  // its own salt
    EXPECT_TRUE(verifyPassword(h, "a long passphrase"));
    EXPECT_FALSE(verifyPassword(h, "a long passphrasE"));
    EXPECT_FALSE(verifyPassword("not a hash", "a long passphrase"));
    EXPECT_FALSE(needsRehash(h, kTestCost));
    EXPECT_TRUE(needsRehash(h, kLoginCost));
}

TEST(Roles, TherapistsMayRunAndEditAdministratorsMayAlsoManage) {
    EXPECT_TRUE(allows(Role::Therapist, Permission::RunSession));
    EXPECT_TRUE(allows(Role::Therapist, Permission::WriteNotes));
    EXPECT_FALSE(allows(Role::Therapist, Permission::ArchiveSubjects));
    EXPECT_FALSE(allows(Role::Therapist, Permission::ChangeConfig));
    EXPECT_TRUE(allows(Role::Admin, Permission::ManageAccounts));
    EXPECT_EQ(parseRole("admin"), Role::Admin);
    try {
        parseRole("root");
        FAIL() << "accepted an unknown role";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("admin or therapist"), std::string::npos);
    }
}

TEST_F(AccountsTest, TheFirstAdministratorOnlyOnAnEmptyDatabase) {
    EXPECT_FALSE(service_.hasAccounts());
    const Actor admin = service_.createFirstAdmin("root", "The Admin", "a long passphrase");
    EXPECT_TRUE(service_.hasAccounts());
    EXPECT_EQ(admin.role, Role::Admin);
    EXPECT_THROW(service_.createFirstAdmin("root2", "", "a long passphrase"), std::logic_error);
    EXPECT_THROW(
        service_.addAccount(admin, "before-accounts", "", Role::Therapist, "a long passphrase"),
        std::invalid_argument);
    EXPECT_THROW(service_.addAccount(admin, "anna", "", Role::Therapist, "anna"),
                 std::invalid_argument);
    EXPECT_EQ(rowsWith(db::audit_action::kAccountCreate), 1u);
}

TEST_F(AccountsTest, AWrongPasswordIsRefusedAndRecorded) {
    service_.createFirstAdmin("root", "", "a long passphrase");
    const LoginResult r = service_.login("root", "the wrong one");
    EXPECT_EQ(r.outcome, LoginOutcome::WrongPassword);
    EXPECT_FALSE(r.actor);
    EXPECT_EQ(r.attempts_left, kMaxFailedLogins - 1);
    EXPECT_NE(r.message.find("wrong user name or password"), std::string::npos);
    EXPECT_EQ(service_.login("nobody", "a long passphrase").outcome, LoginOutcome::UnknownUser);
    EXPECT_EQ(service_.login("before-accounts", "").outcome, LoginOutcome::UnknownUser);
    EXPECT_EQ(rowsWith(db::audit_action::kLoginFailed), 3u);
    // A name that is no account is not kept (it may be a password in the wrong field).
    EXPECT_TRUE(
        db::audit::list(database_.connection(), {std::nullopt, "nobody", std::nullopt}).empty());
    EXPECT_EQ(
        db::audit::list(database_.connection(), {std::nullopt, kUnknownUserName, std::nullopt})
            .size(),
        2u);
    const LoginResult ok = service_.login("root", "a long passphrase");
    ASSERT_TRUE(ok.ok()) << ok.message;
    EXPECT_EQ(ok.actor->user_name, "root");
    EXPECT_EQ(rowsWith(db::audit_action::kLogin), 1u);
}

TEST_F(AccountsTest, FiveFailuresLockTheAccountForFiveMinutes) {
    service_.createFirstAdmin("root", "", "a long passphrase");
    for (int i = 1; i < kMaxFailedLogins; ++i) {
        EXPECT_EQ(service_.login("root", "guess " + std::to_string(i)).outcome,
                  LoginOutcome::WrongPassword);
    }
    const LoginResult locked = service_.login("root", "guess 5");
    EXPECT_EQ(locked.outcome, LoginOutcome::LockedOut);
    ASSERT_TRUE(locked.locked_until);
    EXPECT_EQ(*locked.locked_until, now_ + kLockoutDuration);
    EXPECT_EQ(rowsWith(db::audit_action::kLockout), 1u);
    // Locked: even the right password is refused, until the time has passed.
    now_ += kLockoutDuration - std::chrono::seconds(1);
    EXPECT_EQ(service_.login("root", "a long passphrase").outcome, LoginOutcome::LockedOut);
    now_ += std::chrono::seconds(2);
    EXPECT_TRUE(service_.login("root", "a long passphrase").ok());
    // The count starts again from zero.
    EXPECT_EQ(service_.login("root", "guess").attempts_left, kMaxFailedLogins - 1);
    // A new password set by an administrator ends a lock-out at once.
    const Actor anna = service_.addAccount(*service_.login("root", "a long passphrase").actor,
                                           "anna", "", Role::Therapist, "anna's passphrase");
    for (int i = 0; i < kMaxFailedLogins; ++i) (void)service_.login("anna", "guess");
    EXPECT_EQ(service_.login("anna", "anna's passphrase").outcome, LoginOutcome::LockedOut);
    EXPECT_TRUE(service_.get("anna").locked_until);
    service_.changePassword(*service_.login("root", "a long passphrase").actor, "anna",
                            "anna's second passphrase");
    EXPECT_TRUE(service_.login("anna", "anna's second passphrase").ok());
    EXPECT_EQ(anna.role, Role::Therapist);
}

TEST_F(AccountsTest, ATherapistIsRefusedAnAdministratorsActionWithTheRoleItNeeds) {
    const Actor admin = service_.createFirstAdmin("root", "", "a long passphrase");
    const Actor anna =
        service_.addAccount(admin, "anna", "Anna B.", Role::Therapist, "anna's passphrase");
    try {
        service_.addAccount(anna, "bob", "", Role::Therapist, "bob's passphrase");
        FAIL() << "a therapist added an account";
    } catch (const PermissionDenied& e) {
        EXPECT_EQ(e.required(), Role::Admin);
        EXPECT_STREQ(e.what(),
                     "user 'anna' (therapist) may not manage accounts: that needs the "
                     "administrator role");
    }
    db::Subject s;
    s.code = "P-1";
    s.birth_year = 1970;
    s.body_mass_kg = 70;
    s.height_m = 1.7;
    records::SubjectRecords(database_.connection(), anna).add(s, PlantParams{}.limits);
    try {
        records::SubjectRecords(database_.connection(), anna).setArchived("P-1", true);
        FAIL() << "a therapist archived a subject";
    } catch (const PermissionDenied& e) {
        EXPECT_STREQ(e.what(),
                     "user 'anna' (therapist) may not archive subjects: that needs the "
                     "administrator role");
    }
    EXPECT_THROW(service_.disable(anna, "root"), PermissionDenied);
    EXPECT_THROW(service_.changePassword(anna, "root", "a new passphrase"), PermissionDenied);
    service_.changePassword(anna, "anna", "anna's new passphrase");  // her own: allowed
    EXPECT_TRUE(service_.login("anna", "anna's new passphrase").ok());
    service_.disable(admin, "anna");
    EXPECT_EQ(service_.login("anna", "anna's new passphrase").outcome, LoginOutcome::Disabled);
    EXPECT_THROW(service_.disable(admin, "root"), std::invalid_argument);  // not oneself
}

TEST_F(AccountsTest, AnEditRecordsItsOldAndNewValues) {
    const Actor admin = service_.createFirstAdmin("root", "", "a long passphrase");
    records::SubjectRecords subjects(database_.connection(), admin);
    db::Subject s;
    s.code = "P-2";
    s.birth_year = 1970;
    s.body_mass_kg = 70;
    s.height_m = 1.7;
    subjects.add(s, PlantParams{}.limits);
    s.rom[0] = db::RangeOfMotion{0.1, 1.2};
    subjects.update(s, PlantParams{}.limits);
    const auto rows = db::audit::list(database_.connection(), {"P-2", "root", std::nullopt});
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].action, db::audit_action::kSubjectEdit);
    const auto changes = nlohmann::json::parse(rows[1].changes);
    EXPECT_EQ(changes.size(), 1u) << rows[1].changes;  // only what changed
    EXPECT_TRUE(changes["rom_shoulder"]["old"].is_null());
    EXPECT_DOUBLE_EQ(changes["rom_shoulder"]["new"][1].get<double>(), 1.2);
    service_.logout(admin);
    service_.recordLock(admin);
    EXPECT_EQ(rowsWith(db::audit_action::kLogout), 1u);
    EXPECT_EQ(rowsWith(db::audit_action::kLock), 1u);
    EXPECT_TRUE(db::audit::verify(database_.connection()).ok);
}

}  // namespace
}  // namespace exo::accounts
