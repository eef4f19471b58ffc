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

// verifies: RC-35
TEST(PasswordPolicy, NeedsTenCharactersAndNotTheUserName) {
    using C = AccountProblemCode;
    const auto short_one = passwordProblems("anna", "short");
    ASSERT_EQ(short_one.size(), 1u);
    EXPECT_EQ(short_one[0].code, C::PasswordTooShort);
    EXPECT_EQ(short_one[0].count, 5u);
    EXPECT_EQ(short_one[0].limit, kMinPasswordLength);
    EXPECT_EQ(describe(short_one[0]), "the password has 5 characters: it needs at least 10");
    const auto named = passwordProblems("annabelle01", "AnnaBelle01");
    ASSERT_EQ(named.size(), 1u);
    EXPECT_EQ(named[0].code, C::PasswordIsUserName);
    EXPECT_EQ(describe(named[0]), "the password is the user name: choose another");
    // Both at once, in the policy's order; characters, not UTF-8 bytes ("é" is two).
    const auto two = passwordProblems("anna", "ANNA");
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].code, C::PasswordTooShort);
    EXPECT_EQ(two[1].code, C::PasswordIsUserName);
    EXPECT_EQ(passwordProblems("x", "ééééééééé")[0].count, 9u);  // 18 bytes
    EXPECT_TRUE(passwordProblems("x", "éééééééééé").empty());
    EXPECT_TRUE(passwordProblems("anna", "a long passphrase").empty());
    try {
        checkPassword("anna", "anna");
        FAIL() << "accepted the user name as password";
    } catch (const AccountRefused& e) {
        EXPECT_EQ(e.problems(), two);
        EXPECT_STREQ(e.what(),
                     "the password has 4 characters: it needs at least 10; the password is the "
                     "user name: choose another");
    }
}

// Each refusal of a name or an account change: its code, its name, and the CLI's English.
TEST_F(AccountsTest, RefusalsAreCodesWithTheirEnglishForTheCommandLine) {
    using C = AccountProblemCode;
    const auto refusal = [](auto&& call) -> AccountProblem {
        try {
            call();
        } catch (const AccountRefused& e) {
            EXPECT_EQ(e.problems().size(), 1u);
            EXPECT_EQ(std::string(e.what()), describe(e.problems().front()));
            return e.problems().front();
        }
        ADD_FAILURE() << "not refused";
        return {};
    };
    const AccountProblem form =
        refusal([&] { service_.createFirstAdmin("a b", "", "a long passphrase"); });
    EXPECT_EQ(form, (AccountProblem{C::UserNameForm, "a b", 0, 32}));
    EXPECT_EQ(describe(form), "user name 'a b': give 1 to 32 letters, digits, '.', '-' or '_'");
    const Actor admin = service_.createFirstAdmin("root", "", "a long passphrase");
    EXPECT_EQ(refusal([&] { service_.createFirstAdmin("root2", "", "a long passphrase"); }).code,
              C::FirstAdminExists);
    const AccountProblem reserved = refusal([&] {
        service_.addAccount(admin, "before-accounts", "", Role::Therapist, "a long passphrase");
    });
    EXPECT_EQ(reserved, (AccountProblem{C::UserNameReserved, "before-accounts"}));
    const AccountProblem taken = refusal(
        [&] { service_.addAccount(admin, "root", "", Role::Therapist, "a long passphrase"); });
    EXPECT_EQ(taken, (AccountProblem{C::UserNameTaken, "root"}));
    EXPECT_EQ(describe(taken), "an account named 'root' exists already: choose another name");
    const AccountProblem missing = refusal([&] { service_.disable(admin, "nobody"); });
    EXPECT_EQ(missing, (AccountProblem{C::NoSuchAccount, "nobody"}));
    EXPECT_EQ(describe(missing), "there is no account 'nobody'");
    EXPECT_EQ(refusal([&] { service_.disable(admin, "root"); }).code, C::DisableOwnAccount);
    EXPECT_EQ(refusal([&] { service_.changePassword(admin, "root", "short"); }).code,
              C::PasswordTooShort);
}

// verifies: RC-35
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

// verifies: RC-36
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

// verifies: RC-36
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

// verifies: RC-35 RC-34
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

// verifies: RC-35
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
    EXPECT_EQ(locked.minutes_left, 5);
    EXPECT_EQ(rowsWith(db::audit_action::kLockout), 1u);
    // Locked: even the right password is refused, until the time has passed.
    now_ += std::chrono::seconds(61);  // 3 min 59 s left: "4 more minutes"
    EXPECT_EQ(service_.login("root", "a long passphrase").minutes_left, 4);
    now_ += kLockoutDuration - std::chrono::seconds(62);
    const LoginResult last_second = service_.login("root", "a long passphrase");
    EXPECT_EQ(last_second.outcome, LoginOutcome::LockedOut);
    EXPECT_EQ(last_second.minutes_left, 1);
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

// verifies: RC-36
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

// verifies: RC-34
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
