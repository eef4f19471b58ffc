#include "db/migration_change_notices.h"

#include <fmt/format.h>

namespace exo::db {

void addChangeNotices(Connection&) {}

// One function for every table: the row becomes jsonb only to pick its ids out (the
// trigger's arguments name the columns), and the payload, e.g.
// {"table":"session","op":"update","id":12,"subject_id":3}, is all a listener gets.
// A session's fitted impedance has no subject column: its session's is looked up.
// Not on telemetry_chunk or session_event: a recorder writes them about once a second and
// no page shows them live; a session's start and end change its row.
void addChangeNoticesPostgres(Connection& c) {
    c.exec(fmt::format(R"sql(
CREATE FUNCTION notify_change() RETURNS trigger LANGUAGE plpgsql AS $$
DECLARE
  ids jsonb := to_jsonb(CASE WHEN TG_OP = 'DELETE' THEN OLD ELSE NEW END);
  row_id bigint := (ids ->> TG_ARGV[0])::bigint;
  notice jsonb := jsonb_build_object('table', TG_TABLE_NAME, 'op', lower(TG_OP), 'id', row_id);
BEGIN
  IF TG_TABLE_NAME = 'session_impedance' THEN
    notice := notice || jsonb_build_object(
      'subject_id', (SELECT s.subject_id FROM session s WHERE s.id = row_id));
  ELSIF TG_NARGS > 1 THEN
    notice := notice || jsonb_build_object('subject_id', (ids ->> TG_ARGV[1])::bigint);
  END IF;
  PERFORM pg_notify('{channel}', notice::text);
  RETURN NULL;
END $$;
CREATE TRIGGER subject_notify AFTER INSERT OR UPDATE OR DELETE ON subject
  FOR EACH ROW EXECUTE FUNCTION notify_change('id', 'id');
CREATE TRIGGER exercise_notify AFTER INSERT OR UPDATE OR DELETE ON exercise
  FOR EACH ROW EXECUTE FUNCTION notify_change('id');
CREATE TRIGGER session_notify AFTER INSERT OR UPDATE OR DELETE ON session
  FOR EACH ROW EXECUTE FUNCTION notify_change('id', 'subject_id');
CREATE TRIGGER session_impedance_notify AFTER INSERT OR UPDATE OR DELETE ON session_impedance
  FOR EACH ROW EXECUTE FUNCTION notify_change('session_id');
CREATE TRIGGER learned_weights_notify AFTER INSERT OR UPDATE OR DELETE ON learned_weights
  FOR EACH ROW EXECUTE FUNCTION notify_change('id', 'subject_id');
CREATE TRIGGER audit_notify AFTER INSERT ON audit
  FOR EACH ROW EXECUTE FUNCTION notify_change('id');
)sql",
                       fmt::arg("channel", kChangeChannel)));
}

}  // namespace exo::db
